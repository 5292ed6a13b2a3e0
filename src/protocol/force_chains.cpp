#include "protocol/force_chains.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>
#include <vector>

namespace shearbox::protocol {
namespace {

struct PairForce {
  int body_a;  // < body_b
  int body_b;
  double force;  // N, summed over the pair's sphere contacts
};

std::vector<PairForce> compressed_pairs(std::span<const ContactView> contacts) {
  std::vector<PairForce> pairs;
  for (const ContactView& c : contacts) {
    if (c.body_b == kWallBody || c.body_a == c.body_b) continue;
    pairs.push_back({std::min(c.body_a, c.body_b), std::max(c.body_a, c.body_b), c.normal_force});
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const PairForce& x, const PairForce& y) { return std::pair{x.body_a, x.body_b} < std::pair{y.body_a, y.body_b}; });
  std::vector<PairForce> merged;
  for (const PairForce& p : pairs) {
    if (!merged.empty() && merged.back().body_a == p.body_a && merged.back().body_b == p.body_b)
      merged.back().force += p.force;
    else
      merged.push_back(p);
  }
  std::erase_if(merged, [](const PairForce& p) { return !(p.force > 0.0); });
  return merged;
}

// The strong contacts of each body, for the chain search (compressed-row layout).
struct StrongNetwork {
  std::vector<PairForce> links;
  std::vector<int> first;     // per body + 1: links of body b are entries[first[b] .. first[b + 1])
  std::vector<int> entries;   // link indices
  int other(int link, int body) const { return links[link].body_a == body ? links[link].body_b : links[link].body_a; }
};

StrongNetwork strong_network(const std::vector<PairForce>& pairs, double mean_force, std::size_t body_count) {
  StrongNetwork network;
  for (const PairForce& p : pairs)
    if (p.force > mean_force) network.links.push_back(p);
  network.first.assign(body_count + 1, 0);
  for (const PairForce& p : network.links) {
    ++network.first[static_cast<std::size_t>(p.body_a) + 1];
    ++network.first[static_cast<std::size_t>(p.body_b) + 1];
  }
  std::partial_sum(network.first.begin(), network.first.end(), network.first.begin());
  network.entries.resize(2 * network.links.size());
  std::vector<int> fill(network.first.begin(), network.first.end() - 1);
  for (int l = 0; l < static_cast<int>(network.links.size()); ++l) {
    network.entries[static_cast<std::size_t>(fill[static_cast<std::size_t>(network.links[l].body_a)]++)] = l;
    network.entries[static_cast<std::size_t>(fill[static_cast<std::size_t>(network.links[l].body_b)]++)] = l;
  }
  return network;
}

}  // namespace

ForceChainFigures measure_force_chains(std::span<const ContactView> contacts,
                                       std::span<const Eigen::Vector3d> body_position, double length_unit,
                                       double max_link_angle) {
  ForceChainFigures figures;
  const std::vector<PairForce> pairs = compressed_pairs(contacts);
  if (pairs.empty()) return figures;
  double force_sum = 0.0;
  double largest = 0.0;
  for (const PairForce& p : pairs) {
    force_sum += p.force;
    largest = std::max(largest, p.force);
  }
  figures.contacts = static_cast<std::int64_t>(pairs.size());
  figures.mean_force = force_sum / static_cast<double>(pairs.size());
  figures.largest_force_ratio = largest / figures.mean_force;

  const StrongNetwork network = strong_network(pairs, figures.mean_force, body_position.size());
  if (network.links.empty()) return figures;
  double strong_sum = 0.0;
  double excess_sum = 0.0;  // sum of (f / <f> - 1)
  for (const PairForce& p : network.links) {
    strong_sum += p.force;
    excess_sum += p.force / figures.mean_force - 1.0;
  }
  figures.strong_fraction = static_cast<double>(network.links.size()) / static_cast<double>(pairs.size());
  figures.strong_force_share = strong_sum / force_sum;
  figures.tail_decay_rate = static_cast<double>(network.links.size()) / excess_sum;

  // Strongest first; std::stable_sort keeps the pairs' (body_a, body_b) order among equal forces.
  std::vector<int> order(network.links.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int x, int y) { return network.links[x].force > network.links[y].force; });
  const double smallest_turn_cosine = std::cos(max_link_angle);
  std::vector<char> assigned(network.links.size(), 0);
  std::vector<int> chain_of_body(body_position.size(), -1);  // the chain a body is in, to refuse loops
  double bodies_sum = 0.0;
  double span_sum = 0.0;
  int chain_index = 0;
  for (const int seed : order) {
    if (assigned[seed]) continue;
    assigned[seed] = 1;
    std::deque<int> chain{network.links[seed].body_a, network.links[seed].body_b};
    for (const int body : chain) chain_of_body[static_cast<std::size_t>(body)] = chain_index;
    // Extends the chain past `end`, reached from `previous`, for as long as a link turns little.
    auto extend = [&](int previous, int end, auto&& append) {
      for (;;) {
        const Eigen::Vector3d direction = (body_position[end] - body_position[previous]).normalized();
        int best_link = -1;
        double best_cosine = smallest_turn_cosine;
        for (int e = network.first[static_cast<std::size_t>(end)]; e < network.first[static_cast<std::size_t>(end) + 1];
             ++e) {
          const int link = network.entries[static_cast<std::size_t>(e)];
          const int next = network.other(link, end);
          if (assigned[link] || chain_of_body[static_cast<std::size_t>(next)] == chain_index) continue;
          const double cosine = direction.dot((body_position[next] - body_position[end]).normalized());
          if (cosine > best_cosine) {
            best_cosine = cosine;
            best_link = link;
          }
        }
        if (best_link < 0) return;
        assigned[best_link] = 1;
        previous = end;
        end = network.other(best_link, end);
        chain_of_body[static_cast<std::size_t>(end)] = chain_index;
        append(end);
      }
    };
    extend(chain[0], chain[1], [&](int body) { chain.push_back(body); });
    extend(chain[1], chain[0], [&](int body) { chain.push_front(body); });
    ++chain_index;
    if (chain.size() < 3) continue;
    const double span = (body_position[chain.back()] - body_position[chain.front()]).norm() / length_unit;
    ++figures.chains;
    bodies_sum += static_cast<double>(chain.size());
    span_sum += span;
    figures.longest_chain_bodies = std::max(figures.longest_chain_bodies, static_cast<std::int64_t>(chain.size()));
    figures.longest_chain_span = std::max(figures.longest_chain_span, span);
  }
  if (figures.chains > 0) {
    figures.mean_chain_bodies = bodies_sum / static_cast<double>(figures.chains);
    figures.mean_chain_span = span_sum / static_cast<double>(figures.chains);
  }
  return figures;
}

ForceChainFigures measure_force_chains(const Engine& engine, double length_unit) {
  std::vector<ContactView> contacts;
  engine.collect_contacts(contacts);
  return measure_force_chains(contacts, engine.bodies().position, length_unit);
}

}  // namespace shearbox::protocol
