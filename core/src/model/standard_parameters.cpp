#include "ulel/model/standard_parameters.hpp"

namespace ulel::model {

LinkInertia LinkInertia::fromCentroidal(double mass_kg, const Vec3& c, const Mat3& Ic) noexcept {
  // Parallel-axis theorem: J_O = I_c + m (|c|^2 I - c c^T).
  const Mat3 J = Ic + mass_kg * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
  LinkInertia L;
  L.XX = J(0, 0);
  L.XY = J(0, 1);
  L.XZ = J(0, 2);
  L.YY = J(1, 1);
  L.YZ = J(1, 2);
  L.ZZ = J(2, 2);
  // Khalil's convention stores the products of inertia with the tensor's sign:
  // J = [XX XY XZ; XY YY YZ; XZ YZ ZZ].
  L.MX = mass_kg * c[0];
  L.MY = mass_kg * c[1];
  L.MZ = mass_kg * c[2];
  L.M = mass_kg;
  return L;
}

LinkInertia& LinkInertia::operator+=(const LinkInertia& o) noexcept {
  XX += o.XX;
  XY += o.XY;
  XZ += o.XZ;
  YY += o.YY;
  YZ += o.YZ;
  ZZ += o.ZZ;
  MX += o.MX;
  MY += o.MY;
  MZ += o.MZ;
  M += o.M;
  return *this;
}

Chi groupBaseParameters(const Geometry& geo, const std::array<LinkInertia, kJoints>& L,
                        const JointFriction& f) noexcept {
  const double l1 = geo.l1_m, l2 = geo.l2_m, r3 = geo.r3_m;
  const double m2 = L[1].M, m3 = L[2].M;
  Chi chi;
  chi[0] = L[0].ZZ + l1 * l1 * (m2 + m3);                                      // ZZ1R
  chi[1] = L[0].MX + l1 * (m2 + m3);                                           // MX1R
  chi[2] = L[0].MY;                                                            // MY1
  chi[3] = L[1].ZZ + L[2].YY + 2.0 * L[2].MZ * r3 + (l2 * l2 + r3 * r3) * m3;  // ZZ2R
  chi[4] = L[1].MX + l2 * m3;                                                  // MX2R
  chi[5] = L[1].MY + L[2].MZ + m3 * r3;                                        // MY2R
  chi[6] = L[2].XX - L[2].YY;                                                  // XX3R
  chi[7] = L[2].XY;                                                            // XY3
  chi[8] = L[2].XZ;                                                            // XZ3
  chi[9] = L[2].YZ;                                                            // YZ3
  chi[10] = L[2].ZZ;                                                           // ZZ3
  chi[11] = L[2].MX;                                                           // MX3
  chi[12] = L[2].MY;                                                           // MY3
  chi.segment<3>(13) = f.coulomb_Nm;
  chi.segment<3>(16) = f.viscous_Nmsprad;
  return chi;
}

}  // namespace ulel::model
