#include "controllers/observer/roso.h"

#include <stdexcept>

namespace auvdive {

RosoObserver::RosoObserver(const RosoConfig& config) : model_(config.model) {
  const Matrix4 T = default_transform(model_);
  part_ = partition_model(model_, T);
  if (config.gain == RosoGainChoice::kPaper) {
    set_gain(paper_roso_gain());
  } else {
    RosoDesign d = design_roso(model_, T, config.lmi);
    if (!d.ok()) throw std::runtime_error("ROSO gain design failed: " + d.message);
    set_gain(d.G);
    design_ = std::move(d);
  }
  reset(config.initial_estimate);
}

RosoObserver::RosoObserver(const DiveModel& model, const Matrix4& T, const Matrix2& G,
                           const Vector4& initial_estimate)
    : model_(model), part_(partition_model(model, T)) {
  if (!G.allFinite()) throw std::invalid_argument("RosoObserver: the gain has a non-finite entry");
  set_gain(G);
  reset(initial_estimate);
}

void RosoObserver::set_gain(const Matrix2& G) {
  G_ = G;
  A_err_ = roso_error_matrix(part_, G);
  N_ = roso_nonlinearity_matrix(part_, G);
  K_y_ = A_err_ * G + part_.A12 - G * part_.A22;
  K_u_ = part_.B1 - G * part_.B2;
}

void RosoObserver::reset(const Vector4& x0) {
  z1_initial_ = (part_.T * x0).head<2>();
  chi_set_ = false;
  have_sample_ = false;
}

Vector4 RosoObserver::estimate(const Vector2& y) {
  // chi(0) = z1_hat(0) - G y(0) once the first measurement is known
  if (!chi_set_) {
    chi_ = z1_initial_ - G_ * y;
    chi_set_ = true;
  }
  y_ = y;
  Vector4 z;
  z << chi_ + G_ * y_, y_;
  x_hat_ = part_.T_inv * z;
  have_sample_ = true;
  return x_hat_;
}

void RosoObserver::propagate(const Vector2& u) {
  if (!have_sample_) {
    throw std::logic_error("RosoObserver::propagate: estimate() must come first at each sample");
  }
  chi_ = A_err_ * chi_ + N_ * model_.g(x_hat_) + K_y_ * y_ + K_u_ * u;
  have_sample_ = false;
}

}  // namespace auvdive
