// The paper's claims judged from synthetic results: each claim's yes/no edge, no simulation.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "neurohex/control/forward_model.hpp"
#include "neurohex/report/claims.hpp"
#include "neurohex/report/stages.hpp"

namespace {

using namespace neurohex;
using report::AblationKind;
using report::Verdict;
using sim::TerrainKind;

const report::ReproduceSettings kSettings =
    report::ReproduceSettings::for_mode(report::ReproduceMode::Quick);

/// The verdict of the one claim whose text starts with `prefix`.
Verdict verdict_of(const report::Results& r, const std::string& prefix) {
  const auto claims = report::evaluate_claims(r, kSettings);
  const report::Claim* found = nullptr;
  for (const auto& c : claims)
    if (c.claim.rfind(prefix, 0) == 0) {
      EXPECT_EQ(found, nullptr) << "two claims start with " << prefix;
      found = &c;
    }
  if (!found) return static_cast<Verdict>(-1);
  return found->holds;
}

bool has_claim(const report::Results& r, const std::string& prefix) {
  return verdict_of(r, prefix) != static_cast<Verdict>(-1);
}

report::RunRow run(TerrainKind s, AblationKind a, bool success, cpg::Gait g = cpg::Gait::Wave) {
  report::RunRow row;
  row.scenario = s;
  row.ablation = a;
  row.gait = g;
  row.status = "ok";
  row.success = success;
  if (success) row.time_s = 10.0;
  return row;
}

report::LimitRow limit(TerrainKind s, AblationKind a, std::optional<double> m) {
  report::LimitRow row{s, a, {}, s == TerrainKind::Gap ? 0.34 : 0.175};
  row.search.limit_m = m;
  return row;
}

TEST(Claims, ScenarioHoldsOnlyWhenEverySeedSucceeds) {
  report::Results r;
  EXPECT_EQ(verdict_of(r, "crosses the 0.15 m gap"), Verdict::NotApplicable);
  r.table = {run(TerrainKind::Gap, AblationKind::Full, true),
             run(TerrainKind::Gap, AblationKind::Full, true),
             run(TerrainKind::Gap, AblationKind::PureCpg, false)};
  EXPECT_EQ(verdict_of(r, "crosses the 0.15 m gap"), Verdict::Yes);
  r.table[1].success = false;
  EXPECT_EQ(verdict_of(r, "crosses the 0.15 m gap"), Verdict::No);
  r.table = {run(TerrainKind::Stairs, AblationKind::Full, true)};
  EXPECT_EQ(verdict_of(r, "climbs the stairs"), Verdict::Yes);
  EXPECT_EQ(verdict_of(r, "walks from uneven"), Verdict::NotApplicable);
}

TEST(Claims, LimitHoldsFromThePapersSizeOn) {
  report::Results r;
  EXPECT_EQ(verdict_of(r, "widest gap"), Verdict::NotApplicable);
  r.limits = {limit(TerrainKind::Gap, AblationKind::Full, 0.15),
              limit(TerrainKind::Obstacle, AblationKind::Full, 0.149)};
  EXPECT_EQ(verdict_of(r, "widest gap"), Verdict::Yes);
  EXPECT_EQ(verdict_of(r, "highest obstacle"), Verdict::No);
  r.limits[0].search.limit_m.reset();  // even the easiest gap failed
  EXPECT_EQ(verdict_of(r, "widest gap"), Verdict::No);
}

TEST(Claims, ForwardModelsHoldUpToTheNrmseGoal) {
  report::Results r;
  EXPECT_EQ(verdict_of(r, "forward models predict"), Verdict::NotApplicable);
  std::array<double, kLegCount> legs{};
  legs.fill(0.1);
  legs[3] = 0.25;
  r.train.nrmse = {legs, legs, legs};
  EXPECT_EQ(verdict_of(r, "forward models predict"), Verdict::Yes);
  r.train.nrmse[2][0] = 0.2501;
  EXPECT_EQ(verdict_of(r, "forward models predict"), Verdict::No);
  r.train.nrmse[2][0] = NAN;  // a blown-up leg
  EXPECT_EQ(verdict_of(r, "forward models predict"), Verdict::No);
}

/// 20 samples of wave's own output row: 0 at the start, `at_tail` at the 19th, 1 at the end.
experiment::WeightLog weight_log(double at_tail) {
  experiment::WeightLog log;
  log.size = 1;
  for (int i = 0; i < 20; ++i) {
    const double w = i == 19 ? 1.0 : i == 18 ? at_tail : 0.0;
    log.samples.push_back({i * 10L, cpg::Gait::Wave, 0, {w}});
    log.samples.push_back({i * 10L, cpg::Gait::Wave, 1, {5.0 * i}});  // another row: ignored
  }
  return log;
}

TEST(Claims, WeightsConvergeWhenTheLastTenthMovesLittle) {
  report::Results r;
  EXPECT_EQ(verdict_of(r, "readout weights converge"), Verdict::NotApplicable);
  r.fig4.weight_log = weight_log(0.9);  // the last 10 % moves 10 % of the total
  EXPECT_NEAR(report::weights_moved_share(*r.fig4.weight_log, 0.1), 0.1, 1e-12);
  EXPECT_EQ(verdict_of(r, "readout weights converge"), Verdict::Yes);
  r.fig4.weight_log = weight_log(0.89);
  EXPECT_EQ(verdict_of(r, "readout weights converge"), Verdict::No);
  r.fig4.weight_log->samples.resize(18);  // 9 samples per row: too few to judge
  EXPECT_TRUE(std::isnan(report::weights_moved_share(*r.fig4.weight_log, 0.1)));
  EXPECT_EQ(verdict_of(r, "readout weights converge"), Verdict::NotApplicable);
}

/// The text of the one claim whose text starts with `prefix` (empty when none).
std::string measured_of(const report::Results& r, const std::string& prefix) {
  for (const auto& c : report::evaluate_claims(r, kSettings))
    if (c.claim.rfind(prefix, 0) == 0) return c.measured;
  return {};
}

TEST(Claims, Fig4IsJudgedOnTheReportsOwnTrainingNotOnTheRobotsWeights) {
  report::Results r;
  r.train.weight_log = weight_log(0.0);  // the robot's training: the last 10 % moves all of it
  EXPECT_EQ(verdict_of(r, "readout weights converge"), Verdict::NotApplicable);
  r.fig4.weight_log = weight_log(0.9);
  std::array<double, kLegCount> legs{};
  legs.fill(0.2);
  r.fig4.nrmse = {legs, legs, legs};
  EXPECT_EQ(verdict_of(r, "readout weights converge"), Verdict::Yes);
  const std::string m = measured_of(r, "readout weights converge");
  EXPECT_NE(m.find("RLS λ 1, β 1e-08"), std::string::npos) << m;
  EXPECT_NE(m.find("moves 10 %"), std::string::npos) << m;
  EXPECT_NE(m.find("converged = ≤ 10 %"), std::string::npos) << m;
  EXPECT_NE(m.find("worst NRMSE 0.200"), std::string::npos) << m;
  EXPECT_NE(m.find("the robot's weights: 100 %"), std::string::npos) << m;
  r.fig4 = r.train;  // the robot's log in the report's place would fail the claim
  EXPECT_EQ(verdict_of(r, "readout weights converge"), Verdict::No);
}

TEST(FigureSettings, EachFigureUsesTheStudiesSetting) {
  const auto& f = kSettings.figures;
  // Fig. 3a: the library's reservoir (Table I) with the narrow Gaussian IP first.
  report::Fig3Point sr{report::Fig3Sweep::SpectralRadius, 1.3, true, 0, 0.0, 0.0};
  auto e = report::fig3_point_params(sr, f, 3200);
  EXPECT_DOUBLE_EQ(e.reservoir.spectral_radius, 1.3);
  EXPECT_EQ(e.reservoir.size, 30);
  EXPECT_DOUBLE_EQ(e.reservoir.leak, 0.9);
  EXPECT_EQ(e.ip.rule, reservoir::IpRule::Gaussian);
  EXPECT_DOUBLE_EQ(e.ip.gaussian_std, 0.05);
  EXPECT_DOUBLE_EQ(e.ip.eta, 2e-3);
  EXPECT_EQ(e.ip.schedule, reservoir::IpSchedule::WarmupFirst);
  EXPECT_EQ(e.ip.warmup_steps, 1600);  // half of the training part
  EXPECT_EQ(report::fig3_point_params(sr, f, 1999).ip.warmup_steps, 1000);
  EXPECT_NO_THROW(e.validate("fig3"));
  sr.ip = false;
  EXPECT_EQ(report::fig3_point_params(sr, f, 3200).ip.rule, reservoir::IpRule::Off);
  // Fig. 3b: the robot's forward-model reservoir (leak 0.3) at the point's size.
  report::Fig3Point n{report::Fig3Sweep::Size, 100, false, 0, 0.0, 0.0};
  e = report::fig3_point_params(n, f, 3200);
  EXPECT_EQ(e.reservoir.size, 100);
  EXPECT_DOUBLE_EQ(e.reservoir.leak, 0.3);
  EXPECT_DOUBLE_EQ(e.reservoir.spectral_radius, 0.95);
  EXPECT_EQ(e.ip.rule, reservoir::IpRule::Off);
  // Fig. 4: no forgetting, a weak prior; the robot's own default stays λ 0.99.
  EXPECT_DOUBLE_EQ(f.fig4_rls.forgetting, 1.0);
  EXPECT_DOUBLE_EQ(f.fig4_rls.beta, 1e-8);
  EXPECT_DOUBLE_EQ(control::robot_esn_params().rls.forgetting, 0.99);
  // The real and the simulated recordings are equally long (the IP share is the same).
  for (const auto mode : {report::ReproduceMode::Quick, report::ReproduceMode::Full})
    EXPECT_EQ(report::ReproduceSettings::for_mode(mode).fig3_sim_steps, 4000);
}

/// One trial per point: `sr(v, ip)` for each quick radius, `size(n)` for each quick size.
template <class Sr, class Size>
std::vector<report::Fig3Point> fig3(Sr sr, Size size) {
  std::vector<report::Fig3Point> p;
  for (const bool ip : {false, true}) {
    for (const double v : kSettings.fig3_radii)
      p.push_back({report::Fig3Sweep::SpectralRadius, v, ip, 0, sr(v, ip), 0.0});
    for (const int n : kSettings.fig3_sizes)
      p.push_back({report::Fig3Sweep::Size, static_cast<double>(n), ip, 0, size(n), 0.0});
  }
  return p;
}

TEST(Claims, Fig3EdgesOfRadiusFlatnessAndSize) {
  report::Results r;
  EXPECT_FALSE(has_claim(r, "Fig. 3a: a small"));
  // SR 0.1 worse than 0.95; with IP the medians over SR ≥ 0.95 spread by 0.049 (flat ≤ 0.05);
  // N = 30 is 0.019 worse than N = 100 (tolerance 0.02).
  r.fig3_real = fig3(
      [](double v, bool ip) { return v < 0.5 ? 0.5
                                     : ip    ? 0.2 + (v - 0.95) * 0.049 / 0.55
                                             : 0.3; },
      [](int n) { return n == 30 ? 0.319 : 0.3; });
  EXPECT_EQ(verdict_of(r, "Fig. 3a: a small spectral radius is worse (real"), Verdict::Yes);
  EXPECT_EQ(verdict_of(r, "Fig. 3a: flat for SR ≥ 0.95 with IP (real"), Verdict::Yes);
  EXPECT_EQ(verdict_of(r, "Fig. 3b: N = 30 as good as N = 100 (real"), Verdict::Yes);
  EXPECT_FALSE(has_claim(r, "Fig. 3a: a small spectral radius is worse (simulated"));
  // Just past each edge: SR 0.1 equal to 0.95, a spread of 0.051, N = 30 worse by 0.0201.
  r.fig3_sim = fig3(
      [](double v, bool ip) { return v < 0.5 ? 0.3
                                     : ip    ? 0.3 + (v - 0.95) * 0.051 / 0.55
                                             : 0.3; },
      [](int n) { return n == 30 ? 0.3201 : 0.3; });
  EXPECT_EQ(verdict_of(r, "Fig. 3a: a small spectral radius is worse (simulated"), Verdict::No);
  EXPECT_EQ(verdict_of(r, "Fig. 3a: flat for SR ≥ 0.95 with IP (simulated"), Verdict::No);
  EXPECT_EQ(verdict_of(r, "Fig. 3b: N = 30 as good as N = 100 (simulated"), Verdict::No);
}

TEST(Claims, BestGaitHasMostSuccessesThenTheShortestTime) {
  report::Results r;
  EXPECT_EQ(verdict_of(r, "best gait for gap"), Verdict::No);  // no gait succeeded
  r.matrix = {run(TerrainKind::Gap, AblationKind::Full, true, cpg::Gait::Caterpillar),
              run(TerrainKind::Gap, AblationKind::Full, true, cpg::Gait::Wave)};
  r.matrix[1].time_s = 9.0;  // a tie on successes: wave is faster
  EXPECT_EQ(verdict_of(r, "best gait for gap"), Verdict::No);
  r.matrix[1].time_s = 10.0;  // a full tie: the first gait (wave) stays
  EXPECT_EQ(verdict_of(r, "best gait for gap"), Verdict::No);
  r.matrix[0].time_s = 9.99;
  EXPECT_EQ(verdict_of(r, "best gait for gap"), Verdict::Yes);
  r.matrix.push_back(run(TerrainKind::Gap, AblationKind::Full, true, cpg::Gait::Wave));
  EXPECT_EQ(verdict_of(r, "best gait for gap"), Verdict::No);  // wave: 2 successes
}

TEST(Claims, AblationMarginsAtTheirEdges) {
  report::Results r;
  EXPECT_FALSE(has_claim(r, "adaptation beats the pure CPG"));
  r.limits = {limit(TerrainKind::Obstacle, AblationKind::Full, 0.20),
              limit(TerrainKind::Obstacle, AblationKind::PureCpg, 0.15),
              limit(TerrainKind::Gap, AblationKind::Full, 0.15),
              limit(TerrainKind::Gap, AblationKind::PureCpg, 0.15)};
  EXPECT_EQ(verdict_of(r, "adaptation beats the pure CPG"), Verdict::Yes);
  EXPECT_EQ(verdict_of(r, "adaptation is never behind"), Verdict::Yes);
  r.limits[1].search.limit_m = 0.151;
  r.limits[3].search.limit_m = 0.151;
  EXPECT_EQ(verdict_of(r, "adaptation beats the pure CPG"), Verdict::No);
  EXPECT_EQ(verdict_of(r, "adaptation is never behind"), Verdict::No);
  r.limits[3].search.limit_m.reset();  // not found: no margin to judge
  EXPECT_FALSE(has_claim(r, "adaptation is never behind"));
}

TEST(Claims, ReservoirNeedsMoreSuccessesThanTheTemplate) {
  report::Results r;
  EXPECT_EQ(verdict_of(r, "the reservoir earns"), Verdict::NotApplicable);
  r.table = {run(TerrainKind::Gap, AblationKind::Full, true),
             run(TerrainKind::Gap, AblationKind::Template, true),
             run(TerrainKind::Obstacle, AblationKind::Full, false),
             run(TerrainKind::Obstacle, AblationKind::Template, false)};
  EXPECT_EQ(verdict_of(r, "the reservoir earns"), Verdict::No);  // a tie is not "more"
  r.table[2].success = true;
  EXPECT_EQ(verdict_of(r, "the reservoir earns"), Verdict::Yes);
}

experiment::CourseVariantResult course_variant(const std::string& name, int successes,
                                               std::optional<double> median_s) {
  experiment::CourseVariantResult v;
  v.variant = name;
  v.runs = 5;
  v.successes = successes;
  v.median_time_s = median_s;
  return v;
}

TEST(Claims, CourseAutoMustMatchEveryGaitAndBeatTheEqualOnesAndStayNearTheOracle) {
  const std::string claim = "choosing its own gait";
  report::Results r;
  EXPECT_FALSE(has_claim(r, claim));  // not run: no row
  r.course = {course_variant("auto", 5, 161.4), course_variant("oracle", 5, 153.0),
              course_variant("wave", 5, 202.4), course_variant("tetrapod", 0, std::nullopt)};
  EXPECT_EQ(verdict_of(r, claim), Verdict::Yes);
  r.course[2].median_time_s = 160.0;  // wave as often and faster
  EXPECT_EQ(verdict_of(r, claim), Verdict::No);
  r.course[2] = course_variant("wave", 4, 150.0);  // faster, but less often: auto still wins
  EXPECT_EQ(verdict_of(r, claim), Verdict::Yes);
  r.course[3].successes = 5;  // tetrapod as often, with no median recorded: no time to beat
  EXPECT_EQ(verdict_of(r, claim), Verdict::Yes);
  r.course[3].successes = 0;
  r.course[1].median_time_s = 161.4 / 1.3;  // more than 1.25 × the oracle
  EXPECT_EQ(verdict_of(r, claim), Verdict::No);
  r.course[1].median_time_s = 153.0;
  r.course[0].successes = 3;  // below 4 of 5
  r.course[2].successes = 3;
  EXPECT_EQ(verdict_of(r, claim), Verdict::No);
}

/// A synthetic `neurohex adapt` comparison: every variant and seed with default results.
report::AdaptRun adapt_run(const std::vector<std::string>& variants, int seeds) {
  report::AdaptRun a;
  a.request.variants = variants;
  a.request.seeds = seeds;
  a.request.base.world.changes = {"foot-gain:L1:0.5@40"};
  a.result.results.assign(
      variants.size(), std::vector<experiment::AdaptSeedResult>(static_cast<std::size_t>(seeds)));
  a.result.changed_legs = {leg_index(Leg::L1)};
  return a;
}

constexpr std::size_t kL1 = 3;  // leg_index(Leg::L1)

TEST(Claims, AdaptationNeedsReadaptationStaleYardsticksAndNoExtraEvents) {
  report::Results r;
  EXPECT_FALSE(has_claim(r, "a changed sensor"));
  ASSERT_EQ(leg_index(Leg::L1), static_cast<int>(kL1));
  auto a = adapt_run({"gated", "frozen", "template", "unchanged"}, 1);
  auto& gated = a.result.results[0][0];
  auto& frozen = a.result.results[1][0];
  auto& tmpl = a.result.results[2][0];
  auto& unchanged = a.result.results[3][0];
  gated.readapt_s = 24.6;
  gated.nrmse_last_10s[kL1] = 0.15;
  frozen.nrmse_last_10s[kL1] = 1.16;
  tmpl.nrmse_last_10s[kL1] = 1.57;
  unchanged.events_per_min_after = 0.5;
  gated.events_per_min_after = 2.5;  // the unchanged run's + 2: still allowed
  const auto judge = [&] {
    r.adapt = a;
    return verdict_of(r, "a changed sensor");
  };
  EXPECT_EQ(judge(), Verdict::Yes);
  a.result.results[0][0].events_per_min_after = 2.6;
  EXPECT_EQ(judge(), Verdict::No);
  a.result.results[0][0].events_per_min_after = 2.5;
  a.result.results[0][0].readapt_s = 30.0;  // at the bar
  EXPECT_EQ(judge(), Verdict::Yes);
  a.result.results[0][0].readapt_s = 30.5;
  EXPECT_EQ(judge(), Verdict::No);
  a.result.results[0][0].readapt_s = std::nullopt;  // never
  EXPECT_EQ(judge(), Verdict::No);
  a.result.results[0][0].readapt_s = 24.6;
  a.result.results[1][0].nrmse_last_10s[kL1] = 0.4;  // frozen not stale enough: nothing to learn
  EXPECT_EQ(judge(), Verdict::No);
  a.result.results[1][0].nrmse_last_10s[kL1] = 1.16;
  a.result.results[2][0].nrmse_last_10s[kL1] = 0.3;  // the template copes
  EXPECT_EQ(judge(), Verdict::No);
}

TEST(Claims, ReservoirEarnsItsPlaceWithTwoOfFiveSeedsAheadOfBoth) {
  report::Results r;
  EXPECT_FALSE(has_claim(r, "with foot-gain"));
  auto a = adapt_run({"gated", "frozen", "template"}, 5);
  const auto succeed = [&](std::size_t v, int k) {
    for (int s = 0; s < 5; ++s) a.result.results[v][static_cast<std::size_t>(s)].success = s < k;
  };
  const auto judge = [&] {
    r.earn = a;
    return verdict_of(r, "with foot-gain");
  };
  succeed(0, 5);
  succeed(1, 3);
  succeed(2, 2);
  EXPECT_EQ(judge(), Verdict::Yes);  // 2 ahead of the better yardstick
  succeed(1, 4);
  EXPECT_EQ(judge(), Verdict::No);  // 1 ahead of frozen
  succeed(1, 2);
  succeed(2, 4);
  EXPECT_EQ(judge(), Verdict::No);  // 1 ahead of the template
  succeed(0, 4);
  succeed(2, 2);
  EXPECT_EQ(judge(), Verdict::Yes);  // 4 against 2 and 2
}

TEST(Claims, EveryClaimTextIsUnique) {
  report::Results r;
  r.limits = {limit(TerrainKind::Obstacle, AblationKind::Full, 0.20),
              limit(TerrainKind::Obstacle, AblationKind::PureCpg, 0.15),
              limit(TerrainKind::Gap, AblationKind::Full, 0.15),
              limit(TerrainKind::Gap, AblationKind::PureCpg, 0.15)};
  r.course = {course_variant("auto", 5, 161.4)};
  r.adapt = adapt_run({"gated", "frozen", "template", "unchanged"}, 1);
  r.earn = adapt_run({"gated", "frozen", "template"}, 1);
  const auto claims = report::evaluate_claims(r, kSettings);
  EXPECT_EQ(claims.size(), 18u);
  for (std::size_t i = 0; i < claims.size(); ++i)
    for (std::size_t j = i + 1; j < claims.size(); ++j) EXPECT_NE(claims[i].claim, claims[j].claim);
}

}  // namespace
