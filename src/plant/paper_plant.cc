#include "src/plant/paper_plant.h"

#include <cmath>
#include <sstream>

namespace auvdive {

PaperModelPlant::PaperModelPlant(PaperPlantConfig config) : cfg_(std::move(config)) {
  const double Ts = cfg_.model.Ts;
  if (cfg_.mapping == WaveLoadMapping::kPaper) {
    Dw_ = cfg_.model.D;
  } else {
    Dw_.setZero();
    Dw_(kHeaveVel, 0) = Ts / cfg_.heave_mass;
    Dw_(kPitchRate, 1) = Ts / cfg_.pitch_inertia;
  }
  Dw_ *= cfg_.load_scale;
}

void PaperModelPlant::reset(const Vector4& x0) {
  t_ = 0.0;
  x_ = x0;
  fins_.setZero();
  failure_.clear();
  load_ = cfg_.wave_load ? cfg_.wave_load(t_, x_) : Vector2::Zero();
}

bool PaperModelPlant::advance(const Vector2& u_cmd, double period) {
  if (!failure_.empty()) return false;  // stopped until reset, as the MuJoCo plant
  // The Euler model has one step per Ts; a control period must match it.
  fins_ = slew_and_saturate(fins_, u_cmd, cfg_.limits, period);
  const DiveModel& m = cfg_.model;
  x_ = m.A * x_ + m.g(x_) + m.B * fins_ + Dw_ * load_;
  t_ += period;
  if (!x_.allFinite()) {
    std::ostringstream os;
    os << "paper plant state is not finite at t = " << t_ << " s";
    failure_ = os.str();
    return false;
  }
  if (std::abs(x_[kPitch]) > cfg_.max_abs_pitch || std::abs(x_[kDepth]) > cfg_.max_abs_depth) {
    std::ostringstream os;
    os << "paper plant state left its physical meaning at t = " << t_ << " s: ";
    if (std::abs(x_[kPitch]) > cfg_.max_abs_pitch) {
      os << "pitch " << x_[kPitch] * 180.0 / M_PI << " deg is past +-"
         << cfg_.max_abs_pitch * 180.0 / M_PI << " deg";
    } else {
      os << "depth " << x_[kDepth] << " m is beyond +-" << cfg_.max_abs_depth << " m";
    }
    failure_ = os.str();
    return false;
  }
  load_ = cfg_.wave_load ? cfg_.wave_load(t_, x_) : Vector2::Zero();
  if (substep_hook_) substep_hook_(*this);
  return true;
}

}  // namespace auvdive
