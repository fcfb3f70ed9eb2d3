// The CPU oracle against the paper's equations: truth tables, neighbour sets,
// boundaries (terms outside the grid dropped, never wrapped), the extinction
// timer, advection and the probability field.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "modules/clouds/sim/ca_cpu.h"
#include "shared/clouds_interface.h"

namespace clouds {
namespace {

using Cell = std::tuple<int, int, int>;

CaConfig quietConfig(GridSize size, NeighbourRule rule, uint32_t delay = 0) {
  CaConfig config;
  config.size = size;
  config.rule = rule;
  config.extinctionDelay = delay;
  config.probabilities = {0.0, 0.0, 0.0, 0.0};
  return config;
}

// The neighbour sets written out again from eqs. 4-6 with the paper's
// (i, j, k) = our (x, z, y), independently of neighbourOffsets().
std::set<Cell> paperNeighbours(NeighbourRule rule) {
  switch (rule) {
    case NeighbourRule::Dobashi:  // i+-1, j+-1, k+-1, i+-2, j+-2, k-2
      return {{1, 0, 0}, {-1, 0, 0}, {0, 0, 1}, {0, 0, -1}, {0, 1, 0}, {0, -1, 0},
              {2, 0, 0}, {-2, 0, 0}, {0, 0, 2}, {0, 0, -2}, {0, -2, 0}};
    case NeighbourRule::DobashiWind:  // i+-1, k+-1, j-1
      return {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, -1}};
    case NeighbourRule::Fan2014:  // i+-1, k-1, j-1
      return {{1, 0, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  }
  return {};
}

const NeighbourRule kRules[] = {NeighbourRule::Dobashi, NeighbourRule::DobashiWind, NeighbourRule::Fan2014};

// The need masks the GPU step hashes random numbers for (caNeed*): a voxel
// needs stream s exactly where the rule's outcome depends on r_s (eqs. 1, 3, 7
// with r = 0 and r = 1 differ) and its code is non-zero. Each of the 16 (or 8)
// input combinations is one bit of the masks.
TEST(NeedMasks, AreWhereTheOutcomeDependsOnTheRandomEvent) {
  uint32_t hum = 0, act = 0, near = 0, mask = 0, wantAct = 0, wantHum = 0, wantExt = 0;
  for (uint32_t bit = 0; bit < 16; ++bit) {
    const bool h = bit & 1, a = bit & 2, n = bit & 4, m = bit & 8;  // for ext: h is cld, a is ext, n is f_ext
    const uint32_t one = 1u << bit;
    if (h) hum |= one;
    if (a) act |= one;
    if (n) near |= one;
    if (m) mask |= one;
    auto actNext = [&](bool r) { return !a && h && (n || r); };  // eq. 1
    auto humNext = [&](bool r) { return (h && !a) || r; };       // eq. 3
    auto extNext = [&](bool r) { return !a && h && (n || r); };  // eq. 7 with (cld, ext, f_ext) = (h, a, n)
    if (m && actNext(false) != actNext(true)) wantAct |= one;
    if (m && humNext(false) != humNext(true)) wantHum |= one;
    if (m && extNext(false) != extNext(true)) wantExt |= one;
  }
  EXPECT_EQ(shared::caNeedAct(hum, act, near, mask), wantAct);
  EXPECT_EQ(shared::caNeedHum(hum, act, mask), wantHum);
  EXPECT_EQ(shared::caNeedExt(hum, act, near, mask), wantExt);
  EXPECT_NE(wantAct, 0u);
  EXPECT_NE(wantHum, 0u);
}

TEST(CaRules, TruthTablesOfEquations1To3And7To8) {
  for (NeighbourRule rule : kRules) {
    const GridSize size{7, 7, 7};
    const CaConfig config = quietConfig(size, rule);
    const ProbabilityField field = ProbabilityField::build(config);
    const CpuAutomaton automaton(config, field);
    const auto [ox, oy, oz] = *paperNeighbours(rule).begin();
    for (int bits = 0; bits < 64; ++bits) {
      const bool hum = bits & 1, act = bits & 2, cld = bits & 4, ext = bits & 8, fAct = bits & 16, fExt = bits & 32;
      CaState in(size), out(size);
      const uint32_t probe = size.index(3, 3, 3), neighbour = size.index(3 + ox, 3 + oy, 3 + oz);
      in.hum[probe] = hum;
      in.act[probe] = act;
      in.cld[probe] = cld;
      in.ext[probe] = ext;
      in.act[neighbour] = fAct;
      in.ext[neighbour] = fExt;
      automaton.step(in, out, 0);
      SCOPED_TRACE(std::string(ruleName(rule)) + " case " + std::to_string(bits));
      EXPECT_EQ(out.act[probe], !act && hum && fAct);     // eq. 1
      EXPECT_EQ(out.hum[probe], hum && !act);             // eq. 3
      EXPECT_EQ(out.ext[probe], !ext && cld && fExt);     // eq. 7
      EXPECT_EQ(out.cld[probe], !ext && (cld || act));    // eq. 8 (T_ext = 0)
    }
  }
}

TEST(CaRules, CertainRandomEventsReplaceTheNeighbourTerms) {
  const GridSize size{3, 3, 3};
  CaConfig config = quietConfig(size, NeighbourRule::Fan2014);
  ProbabilityField field = ProbabilityField::build(config);
  const uint32_t probe = size.index(1, 1, 1);
  field.growth[probe] = field.extinction[probe] = 255;
  field.humUnit = field.actUnit = field.extUnit = thresholdUnit(1.0);  // threshold 2^32 - 1
  const CpuAutomaton automaton(config, field);
  for (int bits = 0; bits < 16; ++bits) {
    const bool hum = bits & 1, act = bits & 2, cld = bits & 4, ext = bits & 8;
    CaState in(size), out(size);
    in.hum[probe] = hum;
    in.act[probe] = act;
    in.cld[probe] = cld;
    in.ext[probe] = ext;
    automaton.step(in, out, 0);
    EXPECT_EQ(out.act[probe], !act && hum) << bits;  // f_act | r < p with r < p certain
    EXPECT_EQ(out.hum[probe], 1) << bits;
    EXPECT_EQ(out.ext[probe], !ext && cld) << bits;
    // Outside the shape (zero codes) nothing random happens.
    EXPECT_EQ(out.hum[size.index(0, 0, 0)], 0) << bits;
  }
}

TEST(CaRules, NeighbourSetsMatchThePaper) {
  for (NeighbourRule rule : kRules) {
    const GridSize size{7, 7, 7};
    const CaConfig config = quietConfig(size, rule);
    const ProbabilityField field = ProbabilityField::build(config);
    CaState in(size), out(size);
    std::fill(in.hum.begin(), in.hum.end(), 1);
    in.act[size.index(3, 3, 3)] = 1;
    CpuAutomaton(config, field).step(in, out, 0);
    std::set<Cell> activated;
    for (int z = 0; z < 7; ++z)
      for (int y = 0; y < 7; ++y)
        for (int x = 0; x < 7; ++x)
          if (out.act[size.index(x, y, z)]) activated.insert({3 - x, 3 - y, 3 - z});  // offset from the new cell to the seed
    EXPECT_EQ(activated, paperNeighbours(rule)) << ruleName(rule);
    EXPECT_EQ(neighbourOffsets(rule).size(), paperNeighbours(rule).size());
  }
}

TEST(CaRules, TermsOutsideTheGridAreDroppedNotWrapped) {
  for (NeighbourRule rule : kRules) {
    const GridSize size{4, 4, 4};
    const CaConfig config = quietConfig(size, rule);
    const ProbabilityField field = ProbabilityField::build(config);
    for (const Cell& seed : {Cell{0, 0, 0}, Cell{3, 3, 3}, Cell{0, 3, 0}, Cell{3, 0, 2}, Cell{1, 0, 3}}) {
      CaState in(size), out(size);
      std::fill(in.hum.begin(), in.hum.end(), 1);
      const auto [sx, sy, sz] = seed;
      in.act[size.index(sx, sy, sz)] = 1;
      CpuAutomaton(config, field).step(in, out, 0);
      std::set<Cell> expected;
      for (const auto& [ox, oy, oz] : paperNeighbours(rule)) {
        const int x = sx - ox, y = sy - oy, z = sz - oz;
        if (x >= 0 && y >= 0 && z >= 0 && x < 4 && y < 4 && z < 4) expected.insert({x, y, z});
      }
      std::set<Cell> activated;
      for (int z = 0; z < 4; ++z)
        for (int y = 0; y < 4; ++y)
          for (int x = 0; x < 4; ++x)
            if (out.act[size.index(x, y, z)]) activated.insert({x, y, z});
      EXPECT_EQ(activated, expected) << ruleName(rule) << " seed " << sx << "," << sy << "," << sz;
    }
  }
}

TEST(CaRules, OneWideGrids) {
  for (NeighbourRule rule : kRules) {
    for (const GridSize size : {GridSize{1, 1, 1}, GridSize{1, 5, 1}, GridSize{5, 1, 1}, GridSize{1, 1, 5}}) {
      const CaConfig config = quietConfig(size, rule);
      const ProbabilityField field = ProbabilityField::build(config);
      CaState in(size), out(size);
      std::fill(in.hum.begin(), in.hum.end(), 1);
      in.act[0] = 1;  // the cell at the origin
      CpuAutomaton(config, field).step(in, out, 0);
      EXPECT_EQ(out.act[0], 0);
      EXPECT_EQ(out.cld[0], 1);
      // Exactly the in-grid cells that have the origin as a neighbour.
      for (uint32_t v = 1; v < size.voxels(); ++v) {
        const int x = int(v % size.x), y = int(v / size.x % size.y), z = int(v / size.x / size.y);
        const bool expected = paperNeighbours(rule).count({-x, -y, -z}) > 0;  // origin = v + offset
        EXPECT_EQ(out.act[v], expected) << ruleName(rule) << " " << size.text() << " voxel " << v;
      }
    }
  }
}

TEST(CaRules, ExtinctionDelayDropsTheCloudTExtStepsLater) {
  for (uint32_t delay : {0u, 1u, 3u, 7u}) {
    const GridSize size{1, 1, 1};
    const CaConfig config = quietConfig(size, NeighbourRule::Fan2014, delay);
    const ProbabilityField field = ProbabilityField::build(config);
    const CpuAutomaton automaton(config, field);
    CaState state(size), next(size);
    state.cld[0] = 1;
    state.ext[0] = 1;  // an extinction event at t = 0
    for (uint32_t t = 0; t < delay + 3; ++t) {
      // Eq. 8 would drop the cloud at t = 1; the delay postpones it by T_ext steps.
      EXPECT_EQ(state.cld[0], t <= delay ? 1 : 0) << "T_ext " << delay << " t " << t;
      EXPECT_EQ(state.timer[0], t == 0 || delay == 0 ? 0u : (t <= delay ? delay + 1 - t : 0u)) << "T_ext " << delay << " t " << t;
      automaton.step(state, next, t);
      std::swap(state, next);
    }
  }
}

TEST(CaRules, ExtinctionDuringACountdownDoesNotRestartIt) {
  const GridSize size{2, 1, 1};
  const CaConfig config = quietConfig(size, NeighbourRule::Fan2014, 3);
  const ProbabilityField field = ProbabilityField::build(config);
  const CpuAutomaton automaton(config, field);
  CaState state(size), next(size);
  state.cld = {1, 1};
  state.ext = {1, 0};  // x=0 starts; its ext spreads to x=1 (x-1 neighbour) next step
  automaton.step(state, next, 0);
  EXPECT_EQ(next.timer[0], 3);
  EXPECT_EQ(next.ext[1], 1);
  std::swap(state, next);
  state.ext[0] = 1;  // another event while x=0 counts down
  automaton.step(state, next, 1);
  EXPECT_EQ(next.timer[0], 2);
  EXPECT_EQ(next.timer[1], 3);
}

TEST(CaRules, WindMovesLayersDownwindAndDropsWhatLeaves) {
  const GridSize size{1, 2, 4};
  CaConfig config = quietConfig(size, NeighbourRule::Fan2014);
  config.wind = {true, 0.0, 1.0, {}};  // bottom layer still, top layer one cell per step
  const ProbabilityField field = ProbabilityField::build(config);
  const CpuAutomaton automaton(config, field);
  CaState state(size), next(size);
  state.cld[size.index(0, 0, 1)] = 1;
  state.cld[size.index(0, 1, 1)] = 1;
  for (uint32_t t = 0; t < 3; ++t) {
    automaton.step(state, next, t);
    std::swap(state, next);
  }
  EXPECT_EQ(state.cld[size.index(0, 0, 1)], 1);  // the still layer kept its cloud
  EXPECT_EQ(std::count(state.cld.begin() + 4, state.cld.end(), 1), 0);  // the moving one left the grid at z = 4
}

TEST(CaRules, WindShiftsAccumulateFractionalRates) {
  const uint32_t quarter = 65536 / 4;
  uint32_t moved = 0;
  for (uint32_t t = 0; t < 100; ++t) moved += shared::caWindShift(quarter, t);
  EXPECT_EQ(moved, 25u);
  EXPECT_EQ(shared::caWindShift(65536, 123456), 1u);
  EXPECT_EQ(shared::caWindShift(0, 99), 0u);
}

TEST(ProbabilityField, FallsOffFromTheCentreAndIsZeroOutside) {
  CaConfig config;
  config.size = {32, 32, 32};
  config.shape = {{{0.5f, 0.5f, 0.5f}, {0.25f, 0.25f, 0.25f}}};
  const ProbabilityField field = ProbabilityField::build(config);
  const GridSize& g = config.size;
  EXPECT_EQ(field.growth[g.index(0, 0, 0)], 0);
  EXPECT_EQ(field.extinction[g.index(0, 0, 0)], 0);
  const int centre = field.growth[g.index(15, 15, 15)], edge = field.growth[g.index(22, 15, 15)];
  EXPECT_GT(centre, 240);
  EXPECT_GT(edge, 0);
  EXPECT_LT(edge, centre);
  // Extinction grows towards the edge and more towards the top than the bottom.
  EXPECT_LT(field.extinction[g.index(15, 15, 15)], field.extinction[g.index(15, 21, 15)]);
  EXPECT_GT(field.extinction[g.index(15, 21, 15)], field.extinction[g.index(15, 9, 15)]);
  EXPECT_EQ(field.humThreshold(g.index(15, 15, 15)), uint32_t(centre) * thresholdUnit(config.probabilities.humidity));
}

TEST(InitialState, FollowsSection2Point3) {
  CaConfig config;
  config.size = {24, 24, 24};
  const ProbabilityField field = ProbabilityField::build(config);
  const CaState state = initialState(config, field);
  std::size_t inside = 0, hum = 0, act = 0;
  for (uint32_t v = 0; v < config.size.voxels(); ++v) {
    EXPECT_EQ(state.cld[v], 0);
    EXPECT_EQ(state.ext[v], 0);
    if (state.act[v]) {
      EXPECT_EQ(state.hum[v], 1);  // act only where hum
    }
    if (!field.inside(v)) {
      EXPECT_EQ(state.hum[v] + state.act[v], 0);
      continue;
    }
    ++inside;
    hum += state.hum[v];
    act += state.act[v];
  }
  ASSERT_GT(inside, 1000u);
  EXPECT_NEAR(static_cast<double>(hum) / static_cast<double>(inside), 0.5, 0.05);  // random 0/1
  EXPECT_NEAR(static_cast<double>(act) / static_cast<double>(inside), 0.25, 0.05);
  EXPECT_EQ(initialState(config, field), state);  // same seed, same state
}

}  // namespace
}  // namespace clouds
