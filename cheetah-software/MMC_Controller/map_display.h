// The map's forces as MIT's simulator shows a controller's debug drawing: while the map
// acts, MMC_Controller adds one arrow per leg (FR, FL, HR, HL) to its VisualizationData,
// at the foot, along the force the foot applies to the ground,
//   base = p_W + R_WB p_BF,   direction = s R_WB f_B,   s = kMapArrowMetersPerNewton,
// zero for a leg in swing, and none while the map does not act. MIT's window draws them;
// the headless host reads the forces back from them, in B by MIT's estimate R_WB.
#pragma once

#include "Math/orientation_tools.h"
#include "SimUtilities/VisualizationData.h"
#include "leg_force_hook.h"

namespace mmc_cs {

constexpr float kMapArrowMetersPerNewton = 0.01f;  // 10 N draws 10 cm

inline Vec4<float> MapArrowColor() { return Vec4<float>(1.f, 0.45f, 0.f, 0.9f); }

inline void DrawMapForces(const HookInput& in, const double f_B[4][3], VisualizationData* v) {
  for (int leg = 0; leg < 4; ++leg) {
    ArrowVisualization* a = v->addArrow();
    if (!a) return;
    for (int i = 0; i < 3; ++i) {
      double base = in.p_W[i], dir = 0.0;
      for (int j = 0; j < 3; ++j) {
        base += in.R_WB[i][j] * in.p_BF[leg][j];
        dir += in.R_WB[i][j] * f_B[leg][j];
      }
      a->base_position[i] = static_cast<float>(base);
      a->direction[i] = static_cast<float>(dir) * kMapArrowMetersPerNewton;
    }
    a->color = MapArrowColor();
    a->head_width = 0.02f;
    a->head_length = 0.03f;
    a->shaft_width = 0.01f;
  }
}

// Whether the map's arrows are in `v`; if so, f_B per leg (N) from them, where `quat`
// is the controller's estimated orientation (w, x, y, z), as MIT publishes it.
inline bool ReadMapForces(const VisualizationData& v, const Quat<float>& quat, double f_B[4][3]) {
  const RotMat<float> R_BW = ori::quaternionToRotationMatrix(quat);
  int leg = 0;
  for (size_t k = 0; k < v.num_arrows && leg < 4; ++k) {
    if (v.arrows[k].color != MapArrowColor()) continue;
    const Vec3<float> f = R_BW * v.arrows[k].direction / kMapArrowMetersPerNewton;
    for (int i = 0; i < 3; ++i) f_B[leg][i] = f[i];
    ++leg;
  }
  if (leg == 4) return true;
  for (int l = 0; l < 4; ++l) f_B[l][0] = f_B[l][1] = f_B[l][2] = 0.0;
  return false;
}

}  // namespace mmc_cs
