// The ISPH step's predictor (IsphSolver.H):
//     u* = u + dt (g + nu lap u),  x* = x + dt u*
// with Morris' viscosity and the walls' mirrored velocity; in a porous medium (Akbari's unified
// equation) the body and viscous terms carry 1/c_r and nu_E, and the resistance is point-implicit:
//     u* = (u + dt a + dt (eps K / c_r) v_s) / D,   D = 1 + dt eps K / c_r,   K = a + b eps |u - v_s|.

#include "IsphSolver.H"
#include "IsphConstants.H"

#include <cmath>

namespace sphdem
{

template<int Dim>
void IsphSolver<Dim>::predict(double dt)
{
    withKernel<Dim>(settings_.kernel.kernel, h_, [&](const auto& kernel) { predictWith(kernel, dt); });
    const auto& x = *f_.x;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        all_[i] = x[i] + dt * uStar_[i];
        if (settings_.periodicDomain) settings_.periodicDomain->wrap(all_[i]);
    }
}

template<int Dim>
template<class Kernel>
void IsphSolver<Dim>::predictWith(const Kernel& kernel, double dt)
{
    const std::size_t nf = fluid_.size();
    const auto& x = *f_.x;
    const auto& u = *f_.u;
    const double nu = settings_.nu, R2 = support_ * support_;
    // What drives the water besides the pressure it solves for: gravity and a periodic flow's
    // mean pressure gradient.
    const Vector<Dim> body = settings_.gravity - settings_.meanPressureGradient / settings_.rho0;
    const Domain<Dim>& domain = cells_.domain();
    const PorousCoefficients<Dim>* medium = in_.porous;
    const bool resistance = medium && medium->hasResistance();
    uStar_.resize(nf);
    xOld_ = x;
    double fastestDecay = 0;
#pragma omp parallel for schedule(static) reduction(max : fastestDecay)
    for (long li = 0; li < long(nf); ++li)
    {
        const std::size_t i = std::size_t(li);
        if (isImposed(i))
        {
            uStar_[i] = imposed_->velocity[i];
            if (medium) kappa_[i] = 1;
            continue;
        }
        const double bodyFactor = inertiaFactor(i), nuFactor = viscousFactor(i);
        Vector<Dim> a = bodyFactor * (in_.acceleration ? Vector<Dim>(body + (*in_.acceleration)[i]) : body);
        for (std::size_t q = pairs_.begin(i); q < pairs_.end(i); ++q)
        {
            const unsigned j = pairs_.neighbours[q];
            const Vector<Dim> r = domain.displacement(x[i], all_[j]);
            const double r2 = r.squaredNorm();
            if (r2 >= R2 || r2 == 0) continue;  // the candidates beyond the support skip the root
            const double rn = std::sqrt(r2);
            const double F = laplacianScale_ * kernel.dWdr(rn) * rn / (rn * rn + eta2_);
            const Vector<Dim> du = j < nf ? Vector<Dim>(u[i] - u[j]) : walls_.velocityJump(u[i], r, j - nf);
            a += nuFactor * (2 * nu * volumeOf(j) * F * du);
        }
        if (!medium)
        {
            uStar_[i] = u[i] + dt * a;
            continue;
        }
        // Resistance (a + b |u_r|) u_r per unit water mass, u_r = eps (u - v_s) the superficial
        // slip, point-implicit with |u_r| from the last step. The pressure gradient enters with the
        // same 1/(c_r D) (kappa), so a steady flow balances K eps u = g - grad p / rho exactly
        // (Darcy-Forchheimer in the superficial velocity), and dt K may exceed 1 (sand at the
        // flow's CFL step).
        const double eps = porosity(i);
        const Vector<Dim> vs = resistance ? medium->solidVelocity[i] : Vector<Dim>::Zero();
        const double K = resistance ? medium->linearResistance[i] + medium->quadraticResistance[i] * eps * (u[i] - vs).norm() : 0.0;
        const double decay = bodyFactor * eps * K, D = 1 + dt * decay;
        uStar_[i] = (u[i] + dt * a + (resistance ? Vector<Dim>(dt * decay * vs) : Vector<Dim>::Zero())) / D;
        kappa_[i] = bodyFactor / D;
        fastestDecay = std::max(fastestDecay, decay);
    }
    resistanceRate_ = fastestDecay;
}

#define SPHDEM_ISPH_MEMBERS(Dim) template void IsphSolver<Dim>::predict(double);
SPHDEM_FOR_BOTH_DIMENSIONS(SPHDEM_ISPH_MEMBERS)

}  // namespace sphdem
