#include <catch2/catch.hpp>

#include "planner/core/error.hpp"
#include "planner/io/yaml_doc.hpp"
#include "render/io/options_io.hpp"

using namespace relayfleet;
using Catch::Matchers::Contains;

namespace {

render::io::RenderSettings read(const std::string& yaml) {
  const io::Document doc = io::parse_yaml(yaml, "c.yaml");
  return render::io::render_settings_from(io::Fields(doc, doc.root, "render", render::io::render_keys()));
}

}  // namespace

TEST_CASE("render settings: defaults, ranges, even frame sizes", "[render][io][config]") {
  const render::RenderOptions defaults;
  const auto r = read("enabled: false\nwidth: 640\nfps: 24\nmsaa: 0\n");
  CHECK_FALSE(r.enabled);
  CHECK(r.options.width == 640);
  CHECK(r.options.height == defaults.height);
  CHECK(r.options.fps == 24.0);
  CHECK(r.options.msaa == 0);
  CHECK(read("fps: 30\n").enabled);
  CHECK_THROWS_WITH(read("width: 641\n"), Contains("'render.width'") && Contains("even"));
  CHECK_THROWS_WITH(read("height: 8\n"), Contains("'render.height'") && Contains("[16, 8192]"));
  CHECK_THROWS_WITH(read("fps: 0\n"), Contains("'render.fps'"));
  CHECK_THROWS_WITH(read("msaa: 32\n"), Contains("'render.msaa'"));
  CHECK_THROWS_WITH(read("widht: 640\n"), Contains("did you mean 'width'"));
  CHECK(render::io::pixel_size_problem(1280).empty());
  CHECK_FALSE(render::io::pixel_size_problem(1281).empty());
}
