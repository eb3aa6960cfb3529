#pragma once
// A fixed porous medium as a term of the water's equation (WaterTerm.H): before each step it
// samples the medium (PorousMedium) at the water's positions into the unified equation's
// coefficients, and writes the porosity and grain size into the water set's fields porosity
// and d50 (their one copy, kept with the set for output and restarts).

#include "PorousMedium.H"
#include "terms/WaterTerm.H"

namespace sphdem
{

template<int Dim>
class PorousMediumTerm : public WaterTerm<Dim>
{
public:
    PorousMediumTerm(PorousMedium<Dim> medium, double nu) : medium_(std::move(medium)), nu_(nu) {}

    std::string name() const override { return "porousMedium"; }
    void update(ParticleSet<Dim>& water) override;
    const PorousCoefficients<Dim>* porousMedium() const override { return &coefficients_; }

    const PorousMedium<Dim>& medium() const { return medium_; }

private:
    PorousMedium<Dim> medium_;
    double nu_;
    PorousCoefficients<Dim> coefficients_;
};

extern template class PorousMediumTerm<2>;
extern template class PorousMediumTerm<3>;

}  // namespace sphdem
