#include "controllers/observer/foso.h"

#include <stdexcept>

namespace auvdive {

FosoObserver::FosoObserver(const FosoConfig& config) : model_(config.model) {
  FosoDesign d = design_foso(model_, config.lmi);
  if (!d.ok()) throw std::runtime_error("FOSO gain design failed: " + d.message);
  L_ = d.L;
  design_ = std::move(d);
  reset(config.initial_estimate);
}

FosoObserver::FosoObserver(const DiveModel& model, const Matrix42& L,
                           const Vector4& initial_estimate)
    : model_(model), L_(L) {
  if (!L.allFinite() || !model.A.allFinite() || !model.B.allFinite() || !model.C.allFinite() ||
      !model.g_coef.allFinite()) {
    throw std::invalid_argument("FosoObserver: non-finite model or gain");
  }
  reset(initial_estimate);
}

void FosoObserver::reset(const Vector4& x0) {
  x_hat_ = x0;
  have_sample_ = false;
}

Vector4 FosoObserver::estimate(const Vector2& y) {
  y_ = y;
  have_sample_ = true;
  return x_hat_;
}

void FosoObserver::propagate(const Vector2& u) {
  if (!have_sample_) {
    throw std::logic_error("FosoObserver::propagate: estimate() must come first at each sample");
  }
  x_hat_ = model_.A * x_hat_ + model_.g(x_hat_) + model_.B * u + L_ * (y_ - model_.C * x_hat_);
  have_sample_ = false;
}

}  // namespace auvdive
