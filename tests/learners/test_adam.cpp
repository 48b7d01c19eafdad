#include <gtest/gtest.h>

#include <cmath>

#include "learners/adam.hpp"

namespace mrta {

TEST(Adam, FirstStepMovesEachWeightByTheLearningRate) {
  RowMatrix w(1, 3), g(1, 3);
  w << 1.0, -2.0, 0.5;
  g << 0.3, -5.0, 1e-3;
  std::vector<ParamRef> params = {{"w", &w, &g}};
  AdamDef def;
  def.clip_norm = 0;
  Adam adam(params, def);
  adam.step();
  // Bias-corrected first step: m̂/√v̂ = sign(g).
  EXPECT_NEAR(w(0), 1.0 - 0.01, 1e-6);
  EXPECT_NEAR(w(1), -2.0 + 0.01, 1e-6);
  EXPECT_NEAR(w(2), 0.5 - 0.01, 1e-4);
}

TEST(Adam, MinimisesAQuadratic) {
  RowMatrix w = RowMatrix::Constant(2, 2, 3.0), g(2, 2);
  std::vector<ParamRef> params = {{"w", &w, &g}};
  AdamDef def;
  def.lr = 0.05;
  Adam adam(params, def);
  for (int i = 0; i < 2000; ++i) {
    g = 2.0 * (w.array() - 1.0).matrix();  // d/dw of ||w - 1||²
    adam.step();
  }
  EXPECT_NEAR((w.array() - 1.0).abs().maxCoeff(), 0.0, 1e-3);
  EXPECT_EQ(adam.steps(), 2000);
}

TEST(Adam, ClipsTheGlobalGradientNorm) {
  RowMatrix a(1, 1), ga(1, 1), b(1, 1), gb(1, 1);
  a << 0;
  b << 0;
  ga << 30;
  gb << 40;  // norm 50
  std::vector<ParamRef> params = {{"a", &a, &ga}, {"b", &b, &gb}};
  AdamDef def;
  def.clip_norm = 5;
  Adam adam(params, def);
  EXPECT_DOUBLE_EQ(adam.step(), 50.0);  // reports the norm before clipping
  EXPECT_NEAR(adam.first_moments()[0](0, 0), 0.1 * 3.0, 1e-12);  // (1-β1)·clipped gradient
  EXPECT_NEAR(adam.first_moments()[1](0, 0), 0.1 * 4.0, 1e-12);
}

}  // namespace mrta
