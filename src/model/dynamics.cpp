// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/model/dynamics.hpp"

#include <Eigen/LU>

#include "rrr/model/solve3.hpp"

namespace rrr {

TwistMap twist_map(const Manipulator& m, const Configuration& c) {
  return twist_map(m, c, jacobian_x(m, c).inverse());
}

TwistMap twist_map(const Manipulator& m, const Configuration& c, const Mat3& Jx_inv) {
  TwistMap N;
  N.K = Jx_inv * jacobian_q_diagonal(m, c).asDiagonal();
  for (int i = 0; i < 3; ++i) {
    const Vec2 t = perp(c.n[i]);  // u'(beta_i)
    // dC_i = dP - l3 dphi u'(Phi_i), dE_i = l1 dtheta_i u'(theta_i)
    Mat23 JC = N.K.topRows<2>() - m.l3 * perp(c.u_Phi[i]) * N.K.row(2);
    Mat23 JE = Mat23::Zero();
    JE.col(i) = m.l1 * perp(c.u_theta[i]);
    // dbeta_i = u'(beta_i) . (dC_i - dE_i) / l2
    N.distal_angular[i] = t.transpose() * (JC - JE) / m.l2;
    // v_i = dE_i + r2 dbeta_i u'(beta_i)
    N.distal_com[i] = JE + m.distal.com * t * N.distal_angular[i];
  }
  return N;
}

namespace {
/// G = dV/dq = - sum over bodies of J_body^T m g, the sums in one fixed order (both callers
/// give the same bits).
Vec3 gravity_of(const Manipulator& m, const Configuration& c, const TwistMap& N) {
  Vec3 G = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    G -= m.distal.mass * N.distal_com[i].transpose() * m.gravity;
    G(i) -= m.proximal.mass * m.proximal.com * m.gravity.dot(perp(c.u_theta[i]));
  }
  G -= m.platform_mass * N.platform_com().transpose() * m.gravity;
  return G;
}
}  // namespace

Vec3 gravity_torques(const Manipulator& m, const Configuration& c) {
  return gravity_of(m, c, twist_map(m, c));
}

DynamicsTerms dynamics_terms(const Manipulator& m, const Configuration& c, const Vec3& dq) {
  // One J_x^-1 for the twist map and the bias accelerations (the same matrix both times).
  const Mat3 Jx_inv = jacobian_x(m, c).inverse();
  const TwistMap N = twist_map(m, c, Jx_inv);
  const Pose dp = N.K * dq;
  const double dphi = dp.z();
  const double m1 = m.proximal.mass, m2 = m.distal.mass, m3 = m.platform_mass;
  const double I2 = m.distal.inertia, I3 = m.platform_inertia;
  const double r1 = m.proximal.com, r2 = m.distal.com;

  DynamicsTerms d;
  // Proximal links: fixed-axis rotation, inertia about O_i, no velocity-product term.
  d.M.diagonal().setConstant(m1 * r1 * r1 + m.proximal.inertia + m.motor_inertia);

  // Velocity-product ("bias") accelerations dN dq: the accelerations when ddq = 0.
  // Second derivative of the closures n_i . (dC_i - dE_i) = 0:
  //   J_x ddp = J_q ddq - l2 dbeta_i^2 - l3 dphi^2 n_i . u(Phi_i) - l1 dtheta_i^2 cos(beta_i -
  //   theta_i)
  Vec3 dbeta, closure_bias;
  for (int i = 0; i < 3; ++i) {
    dbeta(i) = N.distal_angular[i] * dq;
    closure_bias(i) = -m.l2 * dbeta(i) * dbeta(i) - m.l3 * dphi * dphi * c.n[i].dot(c.u_Phi[i]) -
                      m.l1 * dq(i) * dq(i) * c.n[i].dot(c.u_theta[i]);
  }
  const Pose ddp_bias = Jx_inv * closure_bias;
  const Vec2 ddP_bias = ddp_bias.head<2>();

  for (int i = 0; i < 3; ++i) {
    const Vec2 t = perp(c.n[i]);
    const Vec2 ddC =
        ddP_bias - m.l3 * ddp_bias.z() * perp(c.u_Phi[i]) + m.l3 * dphi * dphi * c.u_Phi[i];
    const Vec2 ddE = -m.l1 * dq(i) * dq(i) * c.u_theta[i];
    const double ddbeta = t.dot(ddC - ddE) / m.l2;
    const Vec2 a = ddE + r2 * ddbeta * t - r2 * dbeta(i) * dbeta(i) * c.n[i];

    const Mat23& Jv = N.distal_com[i];
    const RowVec3& Jw = N.distal_angular[i];
    d.M += m2 * Jv.transpose() * Jv + I2 * Jw.transpose() * Jw;
    d.Cdq += m2 * Jv.transpose() * a + I2 * Jw.transpose() * ddbeta;
  }
  const Mat23 JP = N.platform_com();
  const RowVec3 Jphi = N.platform_angular();
  d.M += m3 * JP.transpose() * JP + I3 * Jphi.transpose() * Jphi;
  d.Cdq += m3 * JP.transpose() * ddP_bias + I3 * Jphi.transpose() * ddp_bias.z();
  // Without gravity (the paper's horizontal plane) every product in G is a signed zero that
  // the subtractions from +0 leave +0: G = 0 exactly, without the sums.
  const bool no_gravity = m.gravity(0) == 0.0 && m.gravity(1) == 0.0;
  d.G = no_gravity ? Vec3::Zero() : gravity_of(m, c, N);
  return d;
}

Vec3 coulomb_friction(const Manipulator& m, const Vec3& dq) {
  return m.motor_coulomb * (dq / m.motor_coulomb_velocity).array().tanh().matrix();
}

Vec3 direct_dynamics(const Manipulator& m, const DynamicsTerms& d, const Vec3& dq,
                     const Vec3& tau) {
  Vec3 rhs = tau - d.Cdq - d.G - m.motor_damping * dq;
  if (m.motor_coulomb != 0.0) rhs -= coulomb_friction(m, dq);  // F_c = 0: the frictionless sums
  return solve_ldlt(d.M, rhs);  // Eigen's LDL^T, written out (solve3.hpp)
}

Vec3 inverse_dynamics(const Manipulator& m, const DynamicsTerms& d, const Vec3& dq,
                      const Vec3& ddq) {
  Vec3 tau = d.M * ddq + d.Cdq + d.G + m.motor_damping * dq;
  if (m.motor_coulomb != 0.0) tau += coulomb_friction(m, dq);
  return tau;
}

double kinetic_energy(const Manipulator& m, const Configuration& c, const Vec3& dq) {
  const Pose dp = platform_rates(m, c, dq);
  const Vec2 dP = dp.head<2>();
  const double dphi = dp.z();
  double T = 0.5 * m.platform_mass * dP.squaredNorm() + 0.5 * m.platform_inertia * dphi * dphi;
  const double Ip =
      m.proximal.mass * m.proximal.com * m.proximal.com + m.proximal.inertia + m.motor_inertia;
  for (int i = 0; i < 3; ++i) {
    const Vec2 dE = m.l1 * dq(i) * perp(c.u_theta[i]);
    const Vec2 dC = dP - m.l3 * dphi * perp(c.u_Phi[i]);
    const double dbeta = perp(c.n[i]).dot(dC - dE) / m.l2;
    const Vec2 v = dE + m.distal.com * dbeta * perp(c.n[i]);
    T += 0.5 * Ip * dq(i) * dq(i) + 0.5 * m.distal.mass * v.squaredNorm() +
         0.5 * m.distal.inertia * dbeta * dbeta;
  }
  return T;
}

double potential_energy(const Manipulator& m, const Configuration& c) {
  double V = -m.platform_mass * m.gravity.dot(c.p.head<2>());
  for (int i = 0; i < 3; ++i) {
    const Vec2 O = m.base_point(i);
    V -= m.proximal.mass * m.gravity.dot(O + m.proximal.com * c.u_theta[i]);
    V -= m.distal.mass * m.gravity.dot(c.E[i] + m.distal.com * c.n[i]);
  }
  return V + 0.0;  // + 0.0 turns -0 (no gravity) into 0 in the output files
}

}  // namespace rrr
