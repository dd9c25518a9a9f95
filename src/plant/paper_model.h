// The DOLPHIN Mk II model of Yao, Yang and Peng (2017), Sec. 3, exactly as
// printed (see the paper digest, Sec. 2), and the Euler model as a plant.
#pragma once

#include "controllers/dive_model/dive_model.h"

namespace auvdive {

// The surge speed implied by row 3 of the printed A (z' = w - U theta).
inline constexpr double kPaperSpeedInA = 1.852;
// The surge speed the paper's text states.
inline constexpr double kPaperSpeedText = 1.832;

// The elevator / B-column table (decided once, used everywhere):
//
//   input u[0] = bow elevator   = paper B column 2 (acts 0.8 m forward of CG), limit 30 deg
//   input u[1] = stern elevator = paper B column 1 (acts 1.4 m aft of CG),     limit 25 deg
inline constexpr int kPaperColumnOfBow = 1;  // zero-based column of the printed B
inline constexpr int kPaperColumnOfStern = 0;

// The printed matrices, B reordered to [bow, stern], Ts = 0.1 s.
DiveModel paper_model();

// The printed B in the paper's own column order [column 1, column 2].
Matrix42 paper_B_printed();

// The continuous-time matrices implied by the Euler discretization:
// Ac = (A - I) / Ts, Bc = B / Ts (B in [bow, stern] order).
Matrix4 continuous_A(const DiveModel& m);
Matrix42 continuous_B(const DiveModel& m);

}  // namespace auvdive
