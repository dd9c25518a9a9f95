#include "controllers/mpc/offset_free_pc_nmol.h"

#include <stdexcept>
#include <utility>

namespace auvdive {
namespace {

const DisturbanceObserverConfig& checked(const DisturbanceObserverConfig& c) {
  if (c.disturbance == DisturbanceModel::kNone) {
    throw std::invalid_argument("offset-free pc-nmol: the disturbance model must not be none");
  }
  return c;
}

}  // namespace

OffsetFreePcNmolController::OffsetFreePcNmolController(PcNmolConfig mpc,
                                                       const DisturbanceObserverConfig& observer,
                                                       std::function<Vector2()> measured)
    : mpc_(std::move(mpc)), observer_(checked(observer)), measured_(std::move(measured)) {
  if (!measured_) throw std::invalid_argument("offset-free pc-nmol: no measurement given");
  forecast_.setZero(4, mpc_.config().horizon.horizon);
}

void OffsetFreePcNmolController::reset() {
  mpc_.reset();
  started_ = false;
}

ControlOutput OffsetFreePcNmolController::step(const ControlInput& in) {
  if (in.reference == nullptr) throw std::invalid_argument("pc-nmol: step without a reference");
  const Vector2 y = measured_();
  if (!y.allFinite() || !in.x_hat.allFinite() || !in.u_prev.allFinite()) {
    mpc_.set_disturbance_forecast(nullptr);
    return mpc_.step(in);
  }
  if (started_) {
    observer_.predict(in.u_prev);
  } else {
    observer_.reset(in.x_hat);
    started_ = true;
  }
  ControlInput own = in;
  own.x_hat = observer_.update(y);
  observer_.forecast_increments(static_cast<int>(forecast_.cols()), &forecast_);
  mpc_.set_disturbance_forecast(&forecast_);
  return mpc_.step(own);
}

}  // namespace auvdive
