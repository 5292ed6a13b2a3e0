#include "scene/json_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace shearbox::scene {

void IssueList::add(std::string pointer, std::string reason) {
  issues_.push_back(SceneIssue{std::move(pointer), std::move(reason)});
}

std::string child_pointer(const std::string& parent, std::string_view key) {
  std::string pointer = parent + "/";
  for (const char c : key) {
    if (c == '~')
      pointer += "~0";
    else if (c == '/')
      pointer += "~1";
    else
      pointer += c;
  }
  return pointer;
}

std::string child_pointer(const std::string& parent, std::size_t index) {
  return parent + "/" + std::to_string(index);
}

std::string quote_value(const Json& value) {
  constexpr std::size_t kLongest = 60;
  std::string text = value.dump();
  if (text.size() > kLongest) text = text.substr(0, kLongest) + "...";
  return text;
}

std::string format_number(double value) { return fmt::format("{}", value); }

bool Range::contains(double value) const {
  const bool above = lower_end == End::open ? value > lower : value >= lower;
  const bool below = upper_end == End::open ? value < upper : value <= upper;
  return above && below;
}

std::string Range::describe() const {
  const bool bounded_below = std::isfinite(lower);
  const bool bounded_above = std::isfinite(upper);
  if (bounded_below && bounded_above)
    return fmt::format("in {}{}, {}{}", lower_end == End::open ? "(" : "[", format_number(lower),
                       format_number(upper), upper_end == End::open ? ")" : "]");
  if (bounded_below) return (lower_end == End::open ? "> " : ">= ") + format_number(lower);
  return (upper_end == End::open ? "< " : "<= ") + format_number(upper);
}

Range greater_than(double lower) { return Range{.lower = lower, .lower_end = Range::End::open}; }
Range at_least(double lower) { return Range{.lower = lower, .lower_end = Range::End::closed}; }
Range interval(double lower, Range::End lower_end, double upper, Range::End upper_end) {
  return Range{lower, lower_end, upper, upper_end};
}

void ValueReader::fail(std::string reason) const { issues_->add(pointer_, std::move(reason)); }

std::optional<double> ValueReader::number(const Range& range) const {
  if (!present()) return std::nullopt;
  if (!json_->is_number()) {
    fail("must be a number (got " + quote_value(*json_) + ")");
    return std::nullopt;
  }
  const double value = json_->get<double>();
  const bool unbounded = !std::isfinite(range.lower) && !std::isfinite(range.upper);
  if (!unbounded && !range.contains(value)) {
    fail("must be " + range.describe() + " (got " + quote_value(*json_) + ")");
    return std::nullopt;
  }
  return value;
}

std::optional<std::int64_t> ValueReader::integer(std::int64_t minimum) const {
  if (!present()) return std::nullopt;
  // 2^63 as a double: every integral double below it converts to int64 exactly.
  constexpr double kInt64Limit = 9223372036854775808.0;
  const auto reject = [&] {
    fail("must be an integer >= " + std::to_string(minimum) + " (got " + quote_value(*json_) + ")");
    return std::nullopt;
  };
  if (json_->is_number_unsigned()) {
    const auto value = json_->get<std::uint64_t>();
    if (value > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) return reject();
    return static_cast<std::int64_t>(value) >= minimum ? std::optional(static_cast<std::int64_t>(value))
                                                       : reject();
  }
  if (json_->is_number_integer()) {
    const auto value = json_->get<std::int64_t>();
    return value >= minimum ? std::optional(value) : reject();
  }
  if (json_->is_number_float()) {
    const double value = json_->get<double>();
    if (value != std::floor(value) || value < -kInt64Limit || value >= kInt64Limit) return reject();
    const auto integral = static_cast<std::int64_t>(value);
    return integral >= minimum ? std::optional(integral) : reject();
  }
  return reject();
}

std::optional<std::uint64_t> ValueReader::unsigned_integer() const {
  if (!present()) return std::nullopt;
  if (json_->is_number_unsigned()) return json_->get<std::uint64_t>();
  fail("must be an unsigned integer (got " + quote_value(*json_) + ")");
  return std::nullopt;
}

std::optional<bool> ValueReader::boolean() const {
  if (!present()) return std::nullopt;
  if (json_->is_boolean()) return json_->get<bool>();
  fail("must be true or false (got " + quote_value(*json_) + ")");
  return std::nullopt;
}

std::optional<std::string> ValueReader::string() const {
  if (!present()) return std::nullopt;
  if (json_->is_string()) return json_->get<std::string>();
  fail("must be a string (got " + quote_value(*json_) + ")");
  return std::nullopt;
}

std::optional<std::vector<double>> ValueReader::numbers(std::size_t size, const Range& range) const {
  if (!present()) return std::nullopt;
  if (!json_->is_array() || json_->size() != size) {
    fail("must be an array of " + std::to_string(size) + " numbers (got " + quote_value(*json_) + ")");
    return std::nullopt;
  }
  std::vector<double> values;
  bool valid = true;
  for (const auto& element : elements()) {
    const auto value = element.number(range);
    valid = valid && value.has_value();
    values.push_back(value.value_or(0.0));
  }
  if (!valid) return std::nullopt;
  return values;
}

std::optional<Vec3> ValueReader::vec3(const Range& range) const {
  const auto values = numbers(3, range);
  if (!values) return std::nullopt;
  return Vec3{(*values)[0], (*values)[1], (*values)[2]};
}

std::vector<ValueReader> ValueReader::elements() const {
  std::vector<ValueReader> readers;
  if (!present()) return readers;
  if (!json_->is_array()) {
    fail("must be an array (got " + quote_value(*json_) + ")");
    return readers;
  }
  for (std::size_t i = 0; i < json_->size(); ++i)
    readers.emplace_back(&(*json_)[i], child_pointer(pointer_, i), *issues_);
  return readers;
}

ObjectReader::ObjectReader(const ValueReader& value) : value_(value) {
  if (!value_.present()) return;
  is_object_ = value_.json()->is_object();
  if (!is_object_) value_.fail("must be an object (got " + quote_value(*value_.json()) + ")");
}

ObjectReader::~ObjectReader() {
  if (!is_object_ || accept_all_) return;
  std::string accepted;
  for (const auto& key : accepted_) {
    if (!accepted.empty()) accepted += ", ";
    accepted += key;
  }
  for (const auto& [key, unused] : value_.json()->items()) {
    if (std::find(accepted_.begin(), accepted_.end(), key) != accepted_.end()) continue;
    value_.issues().add(child_pointer(value_.pointer(), key),
                        accepted.empty() ? "unknown key (this object takes no keys)"
                                         : "unknown key (accepted keys: " + accepted + ")");
  }
}

const Json* ObjectReader::member(std::string_view key) {
  if (std::find(accepted_.begin(), accepted_.end(), key) == accepted_.end()) accepted_.emplace_back(key);
  if (!is_object_) return nullptr;
  const auto found = value_.json()->find(key);
  return found == value_.json()->end() ? nullptr : &*found;
}

bool ObjectReader::has(std::string_view key) { return member(key) != nullptr; }

ValueReader ObjectReader::optional(std::string_view key) {
  return ValueReader(member(key), child_pointer(value_.pointer(), key), value_.issues());
}

ValueReader ObjectReader::required(std::string_view key) {
  ValueReader reader = optional(key);
  // Inside an absent or mistyped object the missing member is not reported again.
  if (!reader.present() && is_object_) reader.fail("is required");
  return reader;
}

void ObjectReader::refuse(std::string_view key, const std::string& reason) {
  const ValueReader reader = optional(key);
  if (reader.present()) reader.fail(reason);
}

std::vector<std::pair<std::string, ValueReader>> ObjectReader::members() {
  std::vector<std::pair<std::string, ValueReader>> result;
  if (!is_object_) return result;
  accept_all_ = true;
  for (const auto& [key, value] : value_.json()->items())
    result.emplace_back(key, ValueReader(&value, child_pointer(value_.pointer(), key), value_.issues()));
  return result;
}

namespace {

// "line L, column C: REASON" from nlohmann's byte position (1-based: the character that failed).
std::string describe_parse_error(const std::string& text, const Json::parse_error& error) {
  const std::size_t offset = std::min<std::size_t>(error.byte == 0 ? 0 : error.byte - 1, text.size());
  const auto failed = text.begin() + static_cast<std::ptrdiff_t>(offset);
  const auto line = 1 + std::count(text.begin(), failed, '\n');
  const std::size_t newline = offset == 0 ? std::string::npos : text.rfind('\n', offset - 1);
  const std::size_t line_start = newline == std::string::npos ? 0 : newline + 1;
  const std::size_t column = offset - line_start + 1;
  // nlohmann's message reads "[json.exception.parse_error.101] parse error at ...: REASON".
  std::string reason = error.what();
  if (const std::size_t colon = reason.find(": "); colon != std::string::npos) reason = reason.substr(colon + 2);
  return "line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + reason;
}

}  // namespace

namespace {

// Where the parser is, as the JSON pointer of the value it reads: one frame per open object or
// array, with the keys an object has had (a duplicate is refused, not silently the last winning).
class DocumentPosition {
 public:
  // A value starts (a scalar, or an object or array opening).
  void value_starts() {
    if (!frames_.empty() && frames_.back().array) frames_.back().token = std::to_string(frames_.back().elements++);
  }
  void open(bool array) { frames_.push_back({array, 0, "", {}}); }
  void close() { frames_.pop_back(); }
  // A key of the innermost object; throws SceneError when the object had it already.
  void key(const std::string& name) {
    Frame& frame = frames_.back();
    const std::string object = pointer(frames_.size() - 1);
    if (!frame.keys.insert(name).second)
      throw SceneError({SceneIssue{child_pointer(object, name),
                                   "duplicate key \"" + name + "\": " + (object.empty() ? "the root" : object) +
                                       " gives it twice; a JSON reader would silently keep the last, so give it once"}});
    frame.token = name;
  }
  // The pointer of the first `depth` frames' current tokens.
  std::string pointer(std::size_t depth) const {
    std::string result;
    for (std::size_t i = 0; i < depth; ++i)
      result = frames_[i].array ? child_pointer(result, frames_[i].elements - 1) : child_pointer(result, frames_[i].token);
    return result;
  }
  std::string pointer() const { return pointer(frames_.size()); }

 private:
  struct Frame {
    bool array = false;
    std::size_t elements = 0;  // arrays: elements so far
    std::string token;         // the current key or index
    std::set<std::string> keys;
  };
  std::vector<Frame> frames_;
};

}  // namespace

Json parse_json_document(const std::string& text) {
  DocumentPosition position;
  const auto check = [&position](int depth, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        position.value_starts();
        if (depth >= kMaxJsonDepth)
          throw SceneError({SceneIssue{position.pointer(), fmt::format("nested more than {} objects or arrays deep: "
                                                                       "no shearbox file is", kMaxJsonDepth)}});
        position.open(event == Json::parse_event_t::array_start);
        break;
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        position.close();
        break;
      case Json::parse_event_t::key:
        position.key(parsed.get<std::string>());
        break;
      case Json::parse_event_t::value:
        position.value_starts();
        break;
    }
    return true;
  };
  try {
    return Json::parse(text, check);
  } catch (const Json::parse_error& error) {
    throw SceneError({SceneIssue{"", describe_parse_error(text, error)}});
  } catch (const Json::out_of_range& error) {
    // A number beyond the double range ("5e8000000", found by fuzz/): nlohmann gives no position.
    std::string reason = error.what();
    if (const std::size_t bracket = reason.find("] "); bracket != std::string::npos) reason = reason.substr(bracket + 2);
    throw SceneError({SceneIssue{"", reason}});
  }
}

std::string read_text_file(const std::string& path, const std::string& what) {
  // A regular file (a symlink to one is fine): /dev/zero, a FIFO or a folder would read forever
  // or not at all.
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (!error && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw SceneError({SceneIssue{"", "cannot read " + what + " \"" + path + "\": not a regular file"}});
  std::ifstream file(path, std::ios::binary);
  if (!file) throw SceneError({SceneIssue{"", "cannot read " + what + " \"" + path + "\""}});
  // At most kMaxFileBytes, and one more to tell a file that is longer.
  std::string text;
  std::array<char, 1 << 16> block{};
  while (file && text.size() <= kMaxFileBytes) {
    file.read(block.data(), static_cast<std::streamsize>(std::min<std::size_t>(block.size(), kMaxFileBytes + 1 - text.size())));
    text.append(block.data(), static_cast<std::size_t>(file.gcount()));
  }
  if (text.size() > kMaxFileBytes)
    throw SceneError({SceneIssue{"", fmt::format("cannot read {} \"{}\": longer than {} bytes, more than any shearbox "
                                                 "file needs", what, path, kMaxFileBytes)}});
  return text;
}

void read_file_format(ObjectReader& root, std::string_view format, std::int64_t version) {
  const ValueReader format_value = root.required("format");
  if (auto text = format_value.string(); text && *text != format)
    format_value.fail("must be \"" + std::string(format) + "\" (got \"" + *text + "\")");
  const ValueReader version_value = root.required("version");
  if (auto number = version_value.integer(1); number && *number != version)
    version_value.fail("must be " + std::to_string(version) + " (got " + std::to_string(*number) + ")");
}

}  // namespace shearbox::scene
