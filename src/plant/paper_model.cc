#include "src/plant/paper_model.h"

namespace auvdive {

Matrix42 paper_B_printed() {
  Matrix42 B;
  B << -0.0109, -0.0186,  //
      -0.0092, 0.0087,    //
      0, 0,               //
      0, 0;
  return B;
}

DiveModel paper_model() {
  DiveModel m;
  m.Ts = 0.1;
  m.A << 0.9600, 0.0526, 0, 0.0002,  //
      0.0016, 0.9597, 0, -0.0127,    //
      0.1, 0, 1, -0.1852,            //
      0, 0.1, 0, 1;
  const Matrix42 Bp = paper_B_printed();
  m.B.col(kBow) = Bp.col(kPaperColumnOfBow);
  m.B.col(kStern) = Bp.col(kPaperColumnOfStern);
  m.C << 0, 0, 1, 0,  //
      0, 0, 0, 1;
  m.D << 1e-4, 0,  //
      0, 1e-4,     //
      1e-4, 0,     //
      0, 1e-4;
  // g rows: [x1|x1|, x2|x2|, x1 x2] coefficients.
  m.g_coef << -0.0621, 0, 0,  //
      0.0002, -0.0003, 0;
  return m;
}

Matrix4 continuous_A(const DiveModel& m) {
  return (m.A - Matrix4::Identity()) / m.Ts;
}
Matrix42 continuous_B(const DiveModel& m) {
  return m.B / m.Ts;
}

}  // namespace auvdive
