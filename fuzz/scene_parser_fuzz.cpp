// libFuzzer target: scene::parse_scene on arbitrary bytes (scripts/fuzz.sh builds and runs it).
// Every input must parse or be refused with a SceneError: any other exception, a crash, a hang
// or an allocation beyond libFuzzer's -rss_limit_mb is a finding. Findings are copied into
// tests/fuzz_corpus, which the unit suite replays (tests/reliability_test.cpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/scene_error.h"
#include "scene/scene_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    shearbox::scene::parse_scene(text);
  } catch (const shearbox::scene::SceneError&) {
    // a refusal naming the field: the expected outcome for most inputs
  }
  return 0;
}
