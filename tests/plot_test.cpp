// report::write_plot_png: a PNG with its script and data beside it, the same bytes twice.
#include <gtest/gtest.h>

#include <cmath>

#include "cli_test_support.h"
#include "report/plot.h"

namespace shearbox {
namespace {

using testing_support::read_text;
using testing_support::TempDirectory;

report::PlotSpec example_spec() {
  report::PlotSpec spec{"mu_b against x*", "x*", "mu_b", {}, false, false};
  report::PlotCurve line{"dem", {0.0, 0.5, 1.0}, {0.1, 0.6, NAN}, {}, false};
  report::PlotCurve bars{"bullet's", {0.25, 0.75}, {0.3, 0.4}, {0.05, 0.02}, true};
  spec.curves = {line, bars};
  return spec;
}

TEST(Plot, WritesPngScriptAndDataDeterministically) {
  const TempDirectory directory("plot");
  const auto png = directory.path() / "mu.png";
  report::write_plot_png(png, example_spec());
  const std::string first = read_text(png);
  ASSERT_GT(first.size(), 1000u);
  EXPECT_EQ(first.substr(1, 3), "PNG");
  const std::string script = read_text(directory.path() / "mu.gp");
  EXPECT_NE(script.find("'bullet''s'"), std::string::npos) << script;  // quote doubled
  EXPECT_NE(script.find("yerrorbars"), std::string::npos) << script;
  EXPECT_NE(read_text(directory.path() / "mu.dat").find("NaN"), std::string::npos);
  report::write_plot_png(png, example_spec());
  EXPECT_EQ(read_text(png), first);
}

TEST(Plot, LogAxisAndEmptyCurvesStillDraw) {
  const TempDirectory directory("plot_log");
  report::PlotSpec spec{"log", "t", "e", {{"negative only", {-1.0, -2.0}, {1.0, 2.0}, {}, true}}, true, true};
  report::write_plot_png(directory.path() / "log.png", spec);
  EXPECT_TRUE(std::filesystem::exists(directory.path() / "log.png"));
}

TEST(Plot, UnequalLengthsAreRefused) {
  const TempDirectory directory("plot_bad");
  report::PlotSpec spec{"bad", "x", "y", {{"c", {1.0, 2.0}, {1.0}, {}, false}}, false, false};
  EXPECT_THROW(report::write_plot_png(directory.path() / "bad.png", spec), std::invalid_argument);
}

}  // namespace
}  // namespace shearbox
