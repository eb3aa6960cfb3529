#pragma once
// The water's walls: layers of fixed wall particles with full kernel support, each carrying its
// normal n (into the water) and its distance d_w to the true wall surface (createParticles). They
// enter every stage of the water step through this one object, inline inside the pair loops
// (composed at compile time, as SPHinXsys' Contact<Wall> dynamics: no virtual call per pair):
//   predictor  the water's velocity mirrored across the true wall surface (Morris et al. 1997),
//              no-slip or slip (wallCondition)
//   pressure   the projection's Neumann condition dp/dn = rho0/dt (u* - u_w).n as a flux on the
//              right-hand side, so the matrix stays symmetric positive definite and a hydrostatic
//              state is an exact discrete solution
//   corrector  that condition's ghost pressure in the conservative gradient; water within
//              noPenetrationGap of a wall surface does not move further into it

#include "projection/IsphConstants.H"
#include "projection/IsphSettings.H"
#include "particleSet/ParticleSet.H"

#include <algorithm>

namespace sphdem
{

template<int Dim>
class WallBoundary
{
public:
    // walls may be null (no walls); it must have the fields wallNormal and wallDistance.
    WallBoundary(const ParticleSet<Dim>* walls, WallCondition condition, double spacing);

    std::size_t size() const { return walls_ ? walls_->size() : 0; }
    const ParticleSet<Dim>* set() const { return walls_; }
    const Vector<Dim>& normal(std::size_t w) const { return (*normal_)[w]; }

    // u_i - u_w for wall particle w at r = x_i - x_w: u_w = -beta u_i (its normal part only for
    // slip walls), beta = 1 + d_w / d_i, with d_i at least minMirrorDistance spacings and beta at
    // most maxMirrorFactor (a particle nearer the surface than the wall particle is beyond it
    // would otherwise see an unbounded jump).
    Vector<Dim> velocityJump(const Vector<Dim>& ui, const Vector<Dim>& r, std::size_t w) const
    {
        const Vector<Dim>& n = normal(w);
        const double wallDistance = (*distance_)[w];
        const double di = std::max(r.dot(n) - wallDistance, isph::minMirrorDistance * dx_);
        const double beta = std::min(isph::maxMirrorFactor, 1 + wallDistance / di);
        return noSlip_ ? Vector<Dim>(beta * ui) : Vector<Dim>(beta * ui.dot(n) * n);
    }

    // The Neumann condition's flux of the pair (water i, wall w) at r = x_i - x_w on i's row:
    // weight (u*.n)(n.r), weight = (eps) A rho0 / dt with A the pair's Laplacian coefficient. It
    // stands for a ghost pressure p_w = p_i + rho0/dt (u*.n)(n.(x_w - x_i)); walls then add no
    // velocity jump to the divergence (that would count the same flux twice). Both signs of u*.n:
    // stopping only the water that moves in would ratchet the water away from the walls
    // (measured: a drift off the side walls of a tank).
    double projectionFlux(double weight, const Vector<Dim>& uStar, const Vector<Dim>& r, std::size_t w) const
    {
        const Vector<Dim>& n = normal(w);
        return weight * uStar.dot(n) * n.dot(r);
    }

    // The ghost pressure of wall particle w in water particle i's conservative gradient:
    // p_w = p_i + (x_w - x_i).grad_t p - rho0/(kappa dt) (u*.n)(n.(x_i - x_w)), no tension, with
    // the tangential gradient grad_t p from the corrected gradient, so that still water beside a
    // wall of any orientation stays hydrostatic. normalFactor = rho0 / (kappa dt).
    double ghostPressure(double pi, const Vector<Dim>& r, const Vector<Dim>& correctedGradient, double normalFactor,
                         const Vector<Dim>& uStar, std::size_t w) const
    {
        const Vector<Dim>& n = normal(w);
        const Vector<Dim> tangential = correctedGradient - correctedGradient.dot(n) * n;
        return std::max(0.0, pi - r.dot(tangential) - normalFactor * uStar.dot(n) * n.dot(r));
    }

    // How far water at r = x_i - x_w lies beyond the true wall surface of w.
    double gap(const Vector<Dim>& r, std::size_t w) const { return r.dot(normal(w)) - (*distance_)[w]; }

    // Kinematic no-penetration: within noPenetrationGap of the wall surface of w, water does not
    // move further into it. The pressure condition cannot act on free-surface particles (a thin
    // front running along a floor), which otherwise cross the wall.
    void stopPenetration(Vector<Dim>& u, std::size_t w, double gap) const
    {
        const Vector<Dim>& n = normal(w);
        const double un = u.dot(n);
        if (un < 0 && gap < isph::noPenetrationGap * dx_) u -= un * n;
    }

private:
    const ParticleSet<Dim>* walls_;
    const std::vector<Vector<Dim>>* normal_ = nullptr;
    const std::vector<double>* distance_ = nullptr;
    bool noSlip_;
    double dx_;
};

}  // namespace sphdem
