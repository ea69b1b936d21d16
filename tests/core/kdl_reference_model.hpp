#pragma once
// An independent reference for the ULEL dynamics: the same robot as a KDL chain
// (recursive Newton-Euler), built from the model card's modified-DH table and a
// set of standard inertial parameters. Used by the KDL tests and the benchmark.
//
// Modified DH (Khalil, thesis eq. 2.1): ^{i-1}T_i = Rot(x, a_i) Trans(x, d_i) Rot(z, th_i) Trans(z, r_i).
// KDL::Frame::DH_Craig1989(a, alpha, d, theta) = Rot(x, alpha) Trans(x, a) Rot(z, theta) Trans(z, d):
// the same matrix with KDL's "a" = our d_i and KDL's "d" = our r_i. A KDL segment,
// however, applies its joint rotation FIRST (pose(q) = joint.pose(q) * f_tip), so
// one DH row becomes two segments: a fixed segment Rot(x, alpha_i) Trans(x, d_i)
// and a RotZ segment Trans(z, r_i) carrying link i's inertia. The tip of the RotZ
// segment is then exactly frame i, the frame LinkInertia is expressed in.
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

#include <array>
#include <cmath>
#include <numbers>

#include "ulel/model/geometry.hpp"
#include "ulel/model/standard_parameters.hpp"
#include "ulel/types.hpp"

namespace ulel::test {

/// A rigid body in centroidal form: mass, centre of mass in the link frame, and
/// the inertia tensor about the centre of mass (tensor sign for products).
struct CentroidalBody {
  double mass_kg = 0.0;
  Vec3 com_m = Vec3::Zero();
  Mat3 inertia_com_kgm2 = Mat3::Zero();

  [[nodiscard]] model::LinkInertia toLinkInertia() const {
    return model::LinkInertia::fromCentroidal(mass_kg, com_m, inertia_com_kgm2);
  }
};

using Bodies = std::array<CentroidalBody, kJoints>;

inline std::array<model::LinkInertia, kJoints> toLinkInertias(const Bodies& bodies) {
  return {bodies[0].toLinkInertia(), bodies[1].toLinkInertia(), bodies[2].toLinkInertia()};
}

inline KDL::RigidBodyInertia toKdl(const CentroidalBody& b) {
  const Mat3& I = b.inertia_com_kgm2;
  // KDL::RotationalInertia(Ixx, Iyy, Izz, Ixy, Ixz, Iyz) stores the tensor entries
  // as given (same sign convention as Khalil's J = [XX XY XZ; XY YY YZ; XZ YZ ZZ]).
  return KDL::RigidBodyInertia(b.mass_kg, KDL::Vector(b.com_m[0], b.com_m[1], b.com_m[2]),
                               KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
}

/// The ULEL as a KDL chain (6 segments, 3 joints): model card DH table.
inline KDL::Chain makeKdlChain(const model::Geometry& geo, const Bodies& bodies) {
  struct DhRow {
    double alpha_rad, d_m, r_m;
  };
  const std::array<DhRow, kJoints> dh = {DhRow{0.0, 0.0, 0.0}, DhRow{0.0, geo.l1_m, 0.0},
                                         DhRow{-std::numbers::pi / 2.0, geo.l2_m, geo.r3_m}};
  KDL::Chain chain;
  for (size_t i = 0; i < dh.size(); ++i) {
    chain.addSegment(
        KDL::Segment(KDL::Joint(KDL::Joint::Fixed), KDL::Frame::DH_Craig1989(dh[i].d_m, dh[i].alpha_rad, 0.0, 0.0)));
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH_Craig1989(0.0, 0.0, dh[i].r_m, 0.0),
                                  toKdl(bodies[i])));
  }
  return chain;
}

/// Gravity along +x0 (model card): KDL takes the gravity vector itself.
inline KDL::Vector kdlGravity(const model::Geometry& geo) { return KDL::Vector(geo.gravity_mps2, 0.0, 0.0); }

inline KDL::JntArray toJnt(const Vec3& v) {
  KDL::JntArray a(kJoints);
  for (int i = 0; i < kJoints; ++i) a(static_cast<unsigned>(i)) = v[i];
  return a;
}

inline Vec3 fromJnt(const KDL::JntArray& a) { return {a(0), a(1), a(2)}; }

/// A standard-parameter set that groups exactly to chi (inertial part) for geo.
/// Free choices (not identifiable, so anything works; all documented here):
///   m1 = 6 kg, m2 = 6 kg, m3 = 0.5 kg; MZ1 = 0.03, MZ2 = -0.04, MZ3 = 0.005 kg·m;
///   YY3 (about O3) = 0.004 kg·m²; the link-1/2 terms chi does not contain
///   (XX, YY, XY, XZ, YZ about O1, O2) are deliberately non-zero so that a grouping
///   that wrongly depended on them would show. The rest is solved from eq. 2.24:
///   ZZ1 = ZZ1R - l1²(m2+m3), MX1 = MX1R - l1(m2+m3), MY1 = MY1,
///   MX2 = MX2R - l2 m3, MY2 = MY2R - MZ3 - m3 r3, ZZ2 = ZZ2R - YY3 - 2 MZ3 r3 - (l2²+r3²) m3,
///   XX3 = XX3R + YY3, XY3, XZ3, YZ3, ZZ3, MX3, MY3 as in chi.
/// Each body's centroidal inertia is J_O - m(|c|² I - c cᵀ). Note: chi_nom has
/// |XY3| = 0.0035 > ZZ3/2 = 0.0013, which no real body on link 3 can have
/// (|∫xy dm| <= ∫(x²+y²) dm / 2), so link 3's centroidal tensor here is not positive
/// definite. RNE is linear in the inertia entries and does not care.
inline Bodies standardSetFor(const model::Geometry& geo, const Chi& chi) {
  const double l1 = geo.l1_m, l2 = geo.l2_m, r3 = geo.r3_m;
  const double m1 = 6.0, m2 = 6.0, m3 = 0.5;
  const double MZ1 = 0.03, MZ2 = -0.04, MZ3 = 0.005, YY3 = 0.004;
  auto centroidal = [](double m, const Vec3& first_moment, const Mat3& J_origin) {
    CentroidalBody b;
    b.mass_kg = m;
    b.com_m = first_moment / m;
    const Vec3& c = b.com_m;
    b.inertia_com_kgm2 = J_origin - m * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
    return b;
  };
  auto tensor = [](double XX, double XY, double XZ, double YY, double YZ, double ZZ) {
    Mat3 J;
    J << XX, XY, XZ, XY, YY, YZ, XZ, YZ, ZZ;
    return J;
  };
  Bodies bodies;
  bodies[2] = centroidal(m3, Vec3(chi[11], chi[12], MZ3), tensor(chi[6] + YY3, chi[7], chi[8], YY3, chi[9], chi[10]));
  const double ZZ2 = chi[3] - YY3 - 2.0 * MZ3 * r3 - (l2 * l2 + r3 * r3) * m3;
  bodies[1] =
      centroidal(m2, Vec3(chi[4] - l2 * m3, chi[5] - MZ3 - m3 * r3, MZ2), tensor(0.9, 0.011, -0.013, 0.85, 0.017, ZZ2));
  const double ZZ1 = chi[0] - l1 * l1 * (m2 + m3);
  bodies[0] = centroidal(m1, Vec3(chi[1] - l1 * (m2 + m3), chi[2], MZ1), tensor(0.7, -0.021, 0.019, 0.65, -0.023, ZZ1));
  return bodies;
}

}  // namespace ulel::test
