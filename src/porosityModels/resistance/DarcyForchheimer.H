#pragma once
// The Darcy-Forchheimer closures of ResistanceModel.H, one class for the published forms that
// differ only in their constants and whether the linear term has Ergun's or Engelund's porosity
// dependence:
//     a = alpha (1-eps)^2/eps^3 nu/d^2   (Engelund: alpha (1-eps)^3/eps^2 nu/d^2)
//     b = beta (1-eps)/eps^3 / d         (optionally beta (1 + 7.5/KC), van Gent's oscillatory flow)

#include "ResistanceModel.H"

namespace sphdem
{

// A closure's form and default constants (<name>Coeffs may override alpha and beta).
struct ClosureForm
{
    double alpha = 0, beta = 0;
    bool engelundForm = false;       // (1-eps)^3/eps^2 in the linear term instead of (1-eps)^2/eps^3
    bool keuleganCarpenter = false;  // <name>Coeffs may give KC
};

class DarcyForchheimerClosure : public ResistanceModel
{
public:
    DarcyForchheimerClosure(std::string name, const Dictionary& dict, const ClosureForm& form);

    std::string name() const override { return name_; }
    ResistanceCoefficients coefficients(double eps, double d, double nu) const override;
    std::string describe() const override;

private:
    std::string name_;
    bool engelund_;
    double alpha_ = 0, beta_ = 0, kc_ = 0;
    const Dictionary empty_;
};

}  // namespace sphdem
