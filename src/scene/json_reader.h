// Reading a JSON document while collecting every problem, each named by its JSON pointer.
//
// A ValueReader is one value of the document (possibly absent) with its pointer; its accessors
// return std::nullopt and record an issue when the value has the wrong type or is out of range,
// so a caller reads a whole block and the issues of all fields accumulate. An ObjectReader is one
// object: each key the caller asks about is accepted, and when the reader is destroyed every other
// key is reported as unknown, with the list of accepted keys.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scene/scene_error.h"
#include "scene/scene_spec.h"

namespace shearbox::scene {

// Keys keep the order of the file, so the printed scene and the issues follow the document.
using Json = nlohmann::ordered_json;

// Bounds on what shearbox reads: no scene or state file nests deeper than a few levels (a
// 60,000-deep one would exhaust the stack), and a checkpoint of 1e6 bodies is about 250 MB.
inline constexpr int kMaxJsonDepth = 64;
inline constexpr std::size_t kMaxFileBytes = std::size_t{1} << 30;

// Parses JSON text; malformed JSON is a SceneError "line L, column C: REASON"; so are a document
// nested deeper than kMaxJsonDepth and a key given twice in one object (named by its pointer).
Json parse_json_document(const std::string& text);
// The whole file; an unreadable one, one that is not a regular file (a device, a FIFO) or one
// longer than kMaxFileBytes is a SceneError naming `what` and the path.
std::string read_text_file(const std::string& path, const std::string& what);

class IssueList {
 public:
  void add(std::string pointer, std::string reason);
  bool empty() const { return issues_.empty(); }
  const std::vector<SceneIssue>& issues() const { return issues_; }

 private:
  std::vector<SceneIssue> issues_;
};

// RFC 6901: "~" is written "~0" and "/" is written "~1" inside a reference token.
std::string child_pointer(const std::string& parent, std::string_view key);
std::string child_pointer(const std::string& parent, std::size_t index);

// A short rendering of a value for messages: the JSON text, cut when long.
std::string quote_value(const Json& value);
// Shortest text that reads back as the same double (e.g. "0.5", "1e-06").
std::string format_number(double value);

// Accepted interval of a number; each end open or closed, infinite ends are not printed.
struct Range {
  enum class End { open, closed };
  double lower = -std::numeric_limits<double>::infinity();
  End lower_end = End::open;
  double upper = std::numeric_limits<double>::infinity();
  End upper_end = End::open;

  bool contains(double value) const;
  std::string describe() const;  // "> 0", ">= 0", "in (0, 1]"
};
Range greater_than(double lower);
Range at_least(double lower);
Range interval(double lower, Range::End lower_end, double upper, Range::End upper_end);

// One value of the document, or the absence of one (json == nullptr).
class ValueReader {
 public:
  ValueReader(const Json* json, std::string pointer, IssueList& issues)
      : json_(json), pointer_(std::move(pointer)), issues_(&issues) {}

  bool present() const { return json_ != nullptr; }
  const Json* json() const { return json_; }
  const std::string& pointer() const { return pointer_; }
  IssueList& issues() const { return *issues_; }
  // Records an issue at this value's pointer.
  void fail(std::string reason) const;

  // Each returns nullopt when absent (no issue) or invalid (issue recorded).
  std::optional<double> number(const Range& range = {}) const;
  // A number with an integral value (1e12 is accepted as 1000000000000) of at least `minimum`.
  std::optional<std::int64_t> integer(std::int64_t minimum) const;
  std::optional<std::uint64_t> unsigned_integer() const;
  std::optional<bool> boolean() const;
  std::optional<std::string> string() const;
  // An array of exactly `size` numbers, each in `range`.
  std::optional<std::vector<double>> numbers(std::size_t size, const Range& range = {}) const;
  std::optional<Vec3> vec3(const Range& range = {}) const;
  // An array (any length): one reader per element; a non-array gives an issue and no elements.
  std::vector<ValueReader> elements() const;

  // A string that must be one of `names`; `options` pairs each name with its value.
  template <typename Enum>
  std::optional<Enum> choice(std::span<const std::pair<std::string_view, Enum>> options) const {
    const auto text = string();
    if (!text) return std::nullopt;
    for (const auto& [name, value] : options)
      if (name == *text) return value;
    std::string accepted;
    for (const auto& option : options) {
      if (!accepted.empty()) accepted += ", ";
      accepted.append("\"").append(option.first).append("\"");
    }
    fail("must be one of " + accepted + " (got " + quote_value(*json_) + ")");
    return std::nullopt;
  }

 private:
  const Json* json_;
  std::string pointer_;
  IssueList* issues_;
};

// One object of the document. An absent value reads as an empty object; a present value that is
// not an object gives an issue and then reads as empty too.
class ObjectReader {
 public:
  explicit ObjectReader(const ValueReader& value);
  ~ObjectReader();  // reports the keys nobody asked about
  ObjectReader(const ObjectReader&) = delete;
  ObjectReader& operator=(const ObjectReader&) = delete;

  const std::string& pointer() const { return value_.pointer(); }
  bool is_object() const { return is_object_; }
  // Records an issue at the object's own pointer.
  void fail(std::string reason) const { value_.fail(std::move(reason)); }
  bool has(std::string_view key);
  // The member (absent if missing); `key` is accepted.
  ValueReader optional(std::string_view key);
  // The member; records "is required" when missing.
  ValueReader required(std::string_view key);
  // An accepted key that is an error when present here (e.g. a key of another variant).
  void refuse(std::string_view key, const std::string& reason);
  // Accepts every key: used when the block is known to be wrong as a whole.
  void accept_all() { accept_all_ = true; }
  // The members in document order, all accepted (for maps such as materials).
  std::vector<std::pair<std::string, ValueReader>> members();

 private:
  const Json* member(std::string_view key);

  ValueReader value_;
  bool is_object_ = false;
  bool accept_all_ = false;
  std::vector<std::string> accepted_;
};

// The "format" and "version" members that open each of shearbox's state files: an issue unless
// they name `format` and `version`.
void read_file_format(ObjectReader& root, std::string_view format, std::int64_t version);

}  // namespace shearbox::scene
