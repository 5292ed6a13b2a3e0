// The engine's memory layout: bodies, and their spheres with them, stored along a Morton
// (Z-order) curve over the neighbour grid's cells, laid out afresh at every neighbour rebuild
// (LAMMPS' Atom::sort). Bodies close in space are then close in the arrays, so the contact
// loop's reads of both sides' state hit the cache however large the world.
//
// The layout is invisible outside the engine and to the physics:
// - everything the engine shows names bodies and spheres by their input index (DemData::body_id,
//   sphere_id map slots to it; body_slot, sphere_slot back);
// - the contact arithmetic does not see it: a pair slot's side a is the sphere of the smaller
//   input index, and every sphere gathers its slots in the input order of the other sphere
//   (neighbour_list.cpp), so the forces, their sums and so the trajectory are bit for bit those of
//   the input order;
// - the order is a pure function of the sphere positions at the build and the input order (ties
//   by input index), so a restored state lays out the same order as the run that saved it.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/dem_model.h"

namespace shearbox::dem {

// The bodies' order along the curve: for each new slot, the slot the body has now. Empty when the
// bodies are in that order already. Keyed on each body's first sphere in data.sphere_position,
// on cells of 2 (largest radius now) + skin from the spheres' lowest corner.
std::vector<std::int32_t> spatial_body_order(const DemModel& model, const DemData& data);

// Moves every per-body and per-sphere array of `laid_out` (the engine's working copy of the model,
// never the immutable one) and of the data to `body_order` (new slot -> old slot) and updates the
// index maps; returns each sphere's new slot by its old one, for the contacts kept over the
// rebuild (neighbour_list.h). The lists, released before, are built next.
std::vector<std::int32_t> apply_body_order(const std::vector<std::int32_t>& body_order, DemModel& laid_out,
                                           DemData& data);

// The touching pair slots in input order of their spheres (a, then b): the order of the input
// layout's slots, for what the engine shows, saves and sums outside the step.
std::vector<std::int32_t> touching_pairs_in_input_order(const DemData& data);

// values[new] = values[order[new]] (an empty array stays empty: clump-only state of a sphere scene).
template <class T>
void permute(std::vector<T>& values, const std::vector<std::int32_t>& order) {
  if (values.empty()) return;
  std::vector<T> permuted;
  permuted.reserve(order.size());
  for (const std::int32_t old : order) permuted.push_back(values[static_cast<std::size_t>(old)]);
  values = std::move(permuted);
}

// The model in input order (what DemEngine::model() shows) from the laid-out one and the maps of
// `data`: a copy made on demand, so that the engine holds one model, not two (issue 17's bytes
// per sphere).
DemModel input_order_model(const DemModel& laid_out, const DemData& data);

// The identity layout: slot i holds input body (sphere) i.
void set_input_order(const DemModel& model, DemData& data);

}  // namespace shearbox::dem
