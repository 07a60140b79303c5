// Learned model prediction (13)-(17) and adaptation (18)-(23), values by hand.
#include <gtest/gtest.h>

#include "aif/model.hpp"

namespace aif {
namespace {

const MotionParams kInitial{0.82, 1.05, 0.76, 1.35, 0.18};

TEST(Model, PredictionEqs13to17) {
  const PlanarState s{0.0, 0.0, 0.0, 0.5, 0.2};
  const PlanarState n = model_predict(kInitial, s, {1.0, 0.5}, 0.1, 0.2);
  // drag = 1 - 0.18*0.5 = 0.91; v = 0.82*0.5 + 1.05*0.91 = 0.41 + 0.9555
  EXPECT_NEAR(n.v, 1.3655, 1e-12);
  // w = 0.76*0.2 + 1.35*0.5 = 0.152 + 0.675
  EXPECT_NEAR(n.omega, 0.827, 1e-12);
  EXPECT_NEAR(n.x, 0.13655, 1e-12);  // heading 0: x += v dt
  EXPECT_NEAR(n.y, 0.0, 1e-12);
  EXPECT_NEAR(n.theta, 0.0827, 1e-12);
}

TEST(Model, AdaptationEqs18to23) {
  ModelConfig cfg;  // eta 0.025, clip 0.5
  MotionParams m = kInitial;
  const PlanarState s{0.0, 0.0, 0.0, 0.5, 0.2};
  const PlanarState obs{0.0, 0.0, 0.0, 1.5, 1.0};
  const AdaptationResult r = model_adapt(m, cfg, s, {1.0, 0.5}, obs, 0.2);
  EXPECT_NEAR(r.error_v, 0.1345, 1e-12);      // 1.5 - 1.3655
  EXPECT_NEAR(r.error_omega, 0.173, 1e-12);   // 1.0 - 0.827
  EXPECT_NEAR(m.a_v, 0.82 + 0.025 * 0.1345 * 0.5, 1e-12);          // 0.82168125
  EXPECT_NEAR(m.b_v, 1.05 + 0.025 * 0.1345 * 1.0 * 0.91, 1e-12);   // 1.053059875
  EXPECT_NEAR(m.a_w, 0.76 + 0.025 * 0.173 * 0.2, 1e-12);           // 0.760865
  EXPECT_NEAR(m.b_w, 1.35 + 0.025 * 0.173, 1e-12);                 // 1.354325
  // More speed than predicted while turning: less drag than believed, d_turn decreases.
  EXPECT_TRUE(r.adapted_d_turn);
  EXPECT_NEAR(m.d_turn, 0.18 - 0.025 * 0.1345 * 1.05 * 0.5, 1e-12);  // 0.1782346875
}

TEST(Model, AdaptationSignsForReverseCommand) {
  ModelConfig cfg;
  MotionParams m = kInitial;
  // Reversing from rest harder than predicted (-1.2 vs -1.05): the drive gain must grow.
  const PlanarState s{};
  const PlanarState obs{0.0, 0.0, 0.0, -1.2, 0.0};
  model_adapt(m, cfg, s, {-1.0, 0.0}, obs, 0.2);
  EXPECT_NEAR(m.b_v, 1.05 + 0.025 * 0.15, 1e-12);
  EXPECT_DOUBLE_EQ(m.a_v, 0.82);  // v_t = 0: no evidence about retention
  EXPECT_DOUBLE_EQ(m.d_turn, 0.18);
}

TEST(Model, AdaptationIncrementsAreClipped) {
  ModelConfig cfg;
  MotionParams m = kInitial;
  const PlanarState s{0.0, 0.0, 0.0, 0.5, 0.2};
  const PlanarState obs{0.0, 0.0, 0.0, 20.0, -30.0};  // absurd errors
  model_adapt(m, cfg, s, {1.0, 0.5}, obs, 0.2);
  EXPECT_NEAR(m.a_v, 0.82 + 0.025 * 0.5, 1e-12);
  EXPECT_NEAR(m.b_v, 1.05 + 0.025 * 0.5, 1e-12);
  EXPECT_NEAR(m.a_w, 0.76 - 0.025 * 0.5, 1e-12);
  EXPECT_NEAR(m.b_w, 1.35 - 0.025 * 0.5, 1e-12);
  EXPECT_NEAR(m.d_turn, 0.18 - 0.025 * 0.5, 1e-12);
}

TEST(Model, ParametersStayWithinBounds) {
  ModelConfig cfg;
  cfg.eta = 10.0;  // a huge step would leave the bounds without the clamp
  MotionParams m = kInitial;
  const PlanarState s{0.0, 0.0, 0.0, 0.5, 0.2};
  model_adapt(m, cfg, s, {1.0, 0.5}, {0.0, 0.0, 0.0, 20.0, 30.0}, 0.2);
  EXPECT_DOUBLE_EQ(m.a_v, cfg.max.a_v);
  EXPECT_DOUBLE_EQ(m.b_v, cfg.max.b_v);
  EXPECT_DOUBLE_EQ(m.a_w, cfg.max.a_w);
  EXPECT_DOUBLE_EQ(m.b_w, cfg.max.b_w);
  EXPECT_DOUBLE_EQ(m.d_turn, cfg.min.d_turn);
}

TEST(Model, DTurnNotAdaptedWithoutTurning) {
  ModelConfig cfg;
  MotionParams m = kInitial;
  const AdaptationResult r =
      model_adapt(m, cfg, {0, 0, 0, 0.5, 0.0}, {1.0, 0.0}, {0, 0, 0, 2.0, 0.0}, 0.2);
  EXPECT_FALSE(r.adapted_d_turn);
  EXPECT_DOUBLE_EQ(m.d_turn, 0.18);
}

TEST(Model, RepeatedAdaptationConvergesToPlant) {
  // The plant has the model's form, so LMS on exciting commands must close the gap.
  ModelConfig cfg;
  const MotionParams plant{0.86, 1.10, 0.82, 1.45, 0.16};
  MotionParams m = kInitial;
  const double before = params_distance(m, plant);
  const Command cmds[] = {{1.0, 0.0}, {0.6, 0.0}, {0.9, 0.45}, {0.55, -0.75},
                          {0.0, 0.95}, {-0.6, 0.0}, {0.9, -0.45}, {0.55, 0.75}};
  PlanarState s{};
  for (int it = 0; it < 4000; ++it) {
    const Command u = cmds[(it / 7) % 8];
    const PlanarState n = motion_step(plant, s, u, 1.0 / 30.0, 0.2);
    model_adapt(m, cfg, s, u, n, 0.2);
    s = n;
    if (it % 50 == 49) s.v = s.omega = 0.0;
  }
  EXPECT_LT(params_distance(m, plant), 0.2 * before);
}

}  // namespace
}  // namespace aif
