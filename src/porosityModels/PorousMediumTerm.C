#include "PorousMediumTerm.H"

namespace sphdem
{

template<int Dim>
void PorousMediumTerm<Dim>::update(ParticleSet<Dim>& water)
{
    const std::size_t n = water.size();
    auto& eps = water.template addField<scalar>("porosity", 1.0);
    auto& d50 = water.template addField<scalar>("d50");
    PorousCoefficients<Dim>& c = coefficients_;
    c.porosity = &eps;
    c.inertia.resize(n);
    c.viscosityFactor.resize(n);
    c.linearResistance.resize(n);
    c.quadraticResistance.resize(n);
    c.solidVelocity.resize(n, Vector<Dim>::Zero());  // the medium does not move: zero, always
    const auto& x = water.position();
    double worst = 1;
#pragma omp parallel for schedule(static) reduction(max : worst)
    for (std::size_t i = 0; i < n; ++i)
    {
        const PorousLocal l = medium_.at(x[i], nu_);
        eps[i] = l.porosity;
        d50[i] = l.d50;
        c.inertia[i] = l.inertia;
        c.viscosityFactor[i] = l.viscosityFactor;
        c.linearResistance[i] = l.resistance.a;
        c.quadraticResistance[i] = l.resistance.b;
        worst = std::max(worst, l.viscosityFactor / l.inertia);
    }
    c.maxViscosityRatio = worst;
}

template class PorousMediumTerm<2>;
template class PorousMediumTerm<3>;

}  // namespace sphdem
