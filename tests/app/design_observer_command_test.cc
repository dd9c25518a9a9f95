// End-to-end tests of `auvdive design-observer`: the JSON shape, the
// figures, and the exit statuses.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/app/cli_test.h"

namespace auvdive {
namespace {

using nlohmann::json;
using testing::run_auvdive;

void expect_shape(const json& m, std::size_t rows, std::size_t cols) {
  ASSERT_TRUE(m.is_array());
  ASSERT_EQ(m.size(), rows);
  for (const json& r : m) {
    ASSERT_TRUE(r.is_array());
    ASSERT_EQ(r.size(), cols);
    for (const json& v : r) EXPECT_TRUE(v.is_number());
  }
}

TEST(DesignObserverCommand, JsonHasBothDesignsAndThePaperGain) {
  const auto r = run_auvdive("design-observer --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const json j = json::parse(r.output);
  for (const char* design : {"roso", "foso"}) {
    const json& d = j.at(design);
    EXPECT_EQ(d.at("status"), "optimal") << design;
    EXPECT_DOUBLE_EQ(d.at("lipschitz").get<double>(), 0.01);
    EXPECT_GT(d.at("gamma").get<double>(), 0.0);
    EXPECT_GT(d.at("epsilon").get<double>(), 0.0);
    EXPECT_GT(d.at("spectral_radius").get<double>(), 0.0);
    EXPECT_LT(d.at("spectral_radius").get<double>(), 1.0);
    // the LMI bound dominates the linear part's H-infinity norm
    EXPECT_LE(d.at("hinf_norm").get<double>(), d.at("gamma").get<double>());
  }
  expect_shape(j["roso"]["P"], 2, 2);
  expect_shape(j["roso"]["Y"], 2, 2);
  expect_shape(j["roso"]["G"], 2, 2);
  expect_shape(j["foso"]["P"], 4, 4);
  expect_shape(j["foso"]["Y"], 4, 2);
  expect_shape(j["foso"]["L"], 4, 2);
  expect_shape(j["paper"]["G"], 2, 2);
  EXPECT_DOUBLE_EQ(j["paper"]["G"][0][0].get<double>(), 0.7880);
  EXPECT_DOUBLE_EQ(j["paper"]["G"][1][1].get<double>(), 3.2259);
  EXPECT_NEAR(j["paper"]["spectral_radius"].get<double>(), 0.913, 5e-4);
  EXPECT_GT(j["paper"]["hinf_norm"].get<double>(), 0.0);
}

TEST(DesignObserverCommand, TablesByDefault) {
  const auto r = run_auvdive("design-observer --set observer.lipschitz=0.02");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* text : {"ROSO", "FOSO", "Paper", "G = P^-1 Y", "L = P^-1 Y", "Lg = 0.02"}) {
    EXPECT_NE(r.output.find(text), std::string::npos) << text;
  }
}

TEST(DesignObserverCommand, InfeasibleLipschitzConstantExitsOne) {
  const auto r = run_auvdive("design-observer --json --set observer.lipschitz=1");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("infeasible"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Lipschitz"), std::string::npos) << r.output;
}

TEST(DesignObserverCommand, BadOverrideExitsTwo) {
  EXPECT_EQ(run_auvdive("design-observer --set observer.lipschitz=abc").status, 2);
  EXPECT_EQ(run_auvdive("design-observer --set observer.lipschitz=-1").status, 2);
  EXPECT_EQ(run_auvdive("design-observer --set nonsense").status, 2);
}

}  // namespace
}  // namespace auvdive
