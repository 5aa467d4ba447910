// Obstacles in the gas solver (docs/gas.md sec. 4a): the rows of the faces the bodies touch,
// their place in the pressure correction, and the force on each body. The faces themselves
// are classified once in ImmersedBoundary.cpp.
#include <cmath>

#include "gas/GasSolver.hpp"

namespace riser::gas {
namespace {

/// The momentum equations of one component as stored (ap holds 1/aP), writable.
struct Rows {
  double *ap, *ae, *aw, *an, *as, *b, *rest;
};

/// Neighbour offsets of a face in its component's array: east, west, north, south.
struct Offsets {
  std::ptrdiff_t d[4];
};

/// Solid faces: the standard row (assembled as if the body were gas) tells how much momentum
/// the faces around exchange with this one; with φ_P = 0 its residual is −(Σ a_nb φ_nb + b), the
/// force the body must exert on the gas there. Minus that, less the volume forces acting on
/// the gas the face stands for (gravity, body force, coupling source: the body is not gas), is
/// the face's share of the force on the body; it telescopes over the body to the surface
/// integral of pressure and viscous stress. The row then becomes φ_P = 0.
/// Cut faces: the neighbour across the surface (solid, φ = 0 one spacing away) is replaced by
/// the no-slip value at the surface, θ spacings away: D (φ_nb − φ_P) → −D φ_P / θ, i.e.
/// aP += D (1/θ − 1) and a_nb = 0 (Gibou et al. 2002, J. Comput. Phys. 176, 205, Eq. 8 — the
/// Shortley–Weller stencil). aP only grows, so the matrix stays an M-matrix. The force of the
/// wall on the gas, −D (1/θ − 1) φ_P beyond what the standard row already had, goes to the body.
/// Reads φ and the standard rows, writes the modified rows; returns nothing, adds to `force`.
template <class Conductances, class VolumeForce>
void immerseRows(const ImmersedFaces& faces, const Offsets& o, const double* phi, Rows r, Conductances conductances,
                 VolumeForce volume_force, std::vector<Eigen::Vector2d>& force, int component) {
  double* nb[4] = {r.ae, r.aw, r.an, r.as};
  for (std::size_t k = 0; k < faces.solid.size(); ++k) {
    const std::size_t P = faces.solid[k];
    double exchange = r.b[P];
    for (int d = 0; d < 4; ++d) exchange += nb[d][P] * phi[P + o.d[d]];
    force[faces.solid_obstacle[k]][component] += exchange - volume_force(P);
    r.ap[P] = 1.0;
    for (int d = 0; d < 4; ++d) nb[d][P] = 0.0;
    r.b[P] = r.rest[P] = 0.0;
  }
  for (const CutFace& c : faces.cut) {
    const std::size_t P = c.face;
    const std::array<double, 4> D = conductances(P);
    double ap = 1.0 / r.ap[P];
    for (int d = 0; d < 4; ++d) {
      if (c.theta[d] == 1.0) continue;
      const double extra = D[d] * (1.0 / c.theta[d] - 1.0);
      ap += extra;
      nb[d][P] = 0.0;  // multiplied a solid face (zero) anyway
      force[c.obstacle][component] += extra * phi[P];
    }
    r.ap[P] = 1.0 / ap;
  }
}

}  // namespace

// u-faces (i, j): east/west neighbours ±1, north/south ±(nx+1). Conductances of the u-CV's
// faces as the assembly has them: εμ of the cells i and i−1 (x-faces at the centres), εμ at
// the corners (i, j+1) and (i, j) (y-faces).
void GasSolver::immerseRowsU() {
  if (m_ib.empty()) return;
  for (auto& f : m_obstacle_force) f.x() = 0.0;
  const std::ptrdiff_t su = m_grid.nx + 1;
  const double kx = m_ax / m_grid.dx, ky = m_ay / m_grid.dy, vol = m_vol, body = m_params.body_force_x;
  const auto ij = [su](std::size_t P) { return std::pair<int, int>(static_cast<int>(P % su), static_cast<int>(P / su)); };
  const auto conductances = [&](std::size_t P) {
    const auto [i, j] = ij(P);
    return std::array<double, 4>{m_em[ic(i, j)] * kx, m_em[ic(i - 1, j)] * kx, cornerEpsMu(i, j + 1) * ky,
                                 cornerEpsMu(i, j) * ky};
  };
  const auto volume_force = [&](std::size_t P) {
    const auto [i, j] = ij(P);
    return (0.5 * (m_sx[ic(i - 1, j)] + m_sx[ic(i, j)]) + m_eps_u[P] * body) * vol;
  };
  immerseRows(m_ib.u(), Offsets{{1, -1, su, -su}}, m_u.data(),
              Rows{m_cu.ap.data(), m_cu.ae.data(), m_cu.aw.data(), m_cu.an.data(), m_cu.as.data(), m_cu.b.data(),
                   m_cu.rest.data()},
              conductances, volume_force, m_obstacle_force, 0);
}

// v-faces (i, j): east/west ±1, north/south ±nx; x-faces of the v-CV at the corners (i+1, j)
// and (i, j), y-faces at the centres of cells j and j−1.
void GasSolver::immerseRowsV() {
  if (m_ib.empty()) return;
  for (auto& f : m_obstacle_force) f.y() = 0.0;
  const std::ptrdiff_t sv = m_grid.nx;
  const double kx = m_ax / m_grid.dx, ky = m_ay / m_grid.dy, vol = m_vol;
  const double body = m_params.body_force_y - m_params.density * m_params.gravity;
  const auto ij = [sv](std::size_t P) { return std::pair<int, int>(static_cast<int>(P % sv), static_cast<int>(P / sv)); };
  const auto conductances = [&](std::size_t P) {
    const auto [i, j] = ij(P);
    return std::array<double, 4>{cornerEpsMu(i + 1, j) * kx, cornerEpsMu(i, j) * kx, m_em[ic(i, j)] * ky,
                                 m_em[ic(i, j - 1)] * ky};
  };
  const auto volume_force = [&](std::size_t P) {
    const auto [i, j] = ij(P);
    return (0.5 * (m_sy[ic(i, j - 1)] + m_sy[ic(i, j)]) + m_eps_v[P] * body) * vol;
  };
  immerseRows(m_ib.v(), Offsets{{1, -1, sv, -sv}}, m_v.data(),
              Rows{m_cv.ap.data(), m_cv.ae.data(), m_cv.aw.data(), m_cv.an.data(), m_cv.as.data(), m_cv.b.data(),
                   m_cv.rest.data()},
              conductances, volume_force, m_obstacle_force, 1);
}

// Solid faces carry no gas: zero after every update that could have moved them.
void GasSolver::zeroSolidFaces() {
  for (const std::size_t f : m_ib.u().solid) m_u[f] = 0.0;
  for (const std::size_t f : m_ib.v().solid) m_v[f] = 0.0;
}

// Solid faces do not respond to the pressure correction (d = 0): their face coefficient in
// the pressure system is zero, so the system sees the body as a Neumann boundary, and the cells
// enclosed by solid faces drop out (their rows are empty; the solvers give them p' = 0).
// A cut face keeps responding, with the SIMPLEC ã of its own row: the time and drag terms plus
// the wall's D/θ per cut direction (aP − Σ a_nb of the immersed row, taken with the laminar
// viscosity so that the coefficients stay fixed while ε, β and Δt do). Only the convergence
// rate depends on d; without the wall term a face θ ≪ 1 from the surface is corrected ~1/θ
// times too much and pulled back by its next predictor.
void GasSolver::immersePressureSystem() {
  if (m_ib.empty()) return;
  for (const std::size_t f : m_ib.u().solid) m_du[f] = m_system.cx[f] = 0.0;
  for (const std::size_t f : m_ib.v().solid) m_dv[f] = m_system.cy[f] = 0.0;
  const double rho = m_params.density, mu = m_params.viscosity;
  const double k[4] = {m_ax / m_grid.dx, m_ax / m_grid.dx, m_ay / m_grid.dy, m_ay / m_grid.dy};  // E, W, N, S
  const auto wall = [&](const CutFace& c, double eps) {
    double a = 0.0;
    for (int d = 0; d < 4; ++d) a += c.theta[d] < 1.0 ? eps * mu * k[d] / c.theta[d] : 0.0;
    return a;
  };
  for (const CutFace& c : m_ib.u().cut) {
    const double e = m_eps_u[c.face];
    m_du[c.face] = e * m_ax / (e * m_ax / m_du[c.face] + wall(c, e));
    m_system.cx[c.face] = rho * e * m_ax * m_du[c.face];
  }
  for (const CutFace& c : m_ib.v().cut) {
    const double e = m_eps_v[c.face];
    m_dv[c.face] = e * m_ay / (e * m_ay / m_dv[c.face] + wall(c, e));
    m_system.cy[c.face] = rho * e * m_ay * m_dv[c.face];
  }
  m_enclosed.clear();
  const std::size_t nx = static_cast<std::size_t>(m_grid.nx), su = nx + 1;
  for (std::size_t j = 0; j < static_cast<std::size_t>(m_grid.ny); ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t w = i + su * j, s = i + nx * j;
      if (m_system.cx[w] == 0.0 && m_system.cx[w + 1] == 0.0 && m_system.cy[s] == 0.0 && m_system.cy[s + nx] == 0.0)
        m_enclosed.push_back(s);
    }
}

// ω at the corners from the shear derivatives of the last refreshDerived() (the ghosts carry
// the sides' conditions), averaged to the centre as |S| is.
void GasSolver::cellVorticity(std::span<double> out) const {
  const std::size_t sc = static_cast<std::size_t>(m_grid.nx) + 1;
  for (int j = 0; j < m_grid.ny; ++j) {
    for (int i = 0; i < m_grid.nx; ++i) {
      const std::size_t k = i + sc * j;
      double w = 0.0;
      for (const std::size_t c : {k, k + 1, k + sc, k + sc + 1}) w += m_dvdx[c] - m_dudy[c];
      out[ic(i, j)] = 0.25 * w;
    }
  }
}

}  // namespace riser::gas
