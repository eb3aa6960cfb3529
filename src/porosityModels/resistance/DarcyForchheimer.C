#include "DarcyForchheimer.H"

#include <sstream>

namespace sphdem
{

DarcyForchheimerClosure::DarcyForchheimerClosure(std::string name, const Dictionary& dict, const ClosureForm& form)
    : name_(std::move(name)), engelund_(form.engelundForm)
{
    const Dictionary* c = dict.findDict(name_ + "Coeffs");
    if (!c) c = &empty_;
    std::vector<std::string> known{"alpha", "beta"};
    if (form.keuleganCarpenter) known.push_back("KC");
    c->warnUnknownKeys(known);
    const auto nonNegative = [](double v) { return v >= 0; };
    alpha_ = c->getCheckedOrDefault<double>("alpha", form.alpha, nonNegative, "a linear resistance constant alpha >= 0");
    beta_ = c->getCheckedOrDefault<double>("beta", form.beta, nonNegative, "a quadratic resistance constant beta >= 0");
    if (form.keuleganCarpenter && c->found("KC"))
    {
        // van Gent's oscillatory-flow term: beta (1 + 7.5/KC), KC = U T / (eps d).
        kc_ = c->getChecked<double>("KC", [](double v) { return v > 0; }, "a Keulegan-Carpenter number > 0");
    }
}

ResistanceCoefficients DarcyForchheimerClosure::coefficients(double eps, double d, double nu) const
{
    const double solid = 1 - eps, eps3 = eps * eps * eps;
    const double linear = engelund_ ? solid * solid * solid / (eps * eps) : solid * solid / eps3;
    const double beta = kc_ > 0 ? beta_ * (1 + 7.5 / kc_) : beta_;
    return {alpha_ * linear * nu / (d * d), beta * solid / eps3 / d};
}

std::string DarcyForchheimerClosure::describe() const
{
    std::ostringstream os;
    os << name_ << " (alpha " << alpha_ << ", beta " << beta_;
    if (kc_ > 0) os << " x (1 + 7.5/KC), KC " << kc_;
    os << ")";
    return os.str();
}

namespace
{

// A closure of this form is one line here: its name and its published constants.
ResistanceModel::Table::Factory closure(const std::string& name, const ClosureForm& form)
{
    return [name, form](const Dictionary& dict) { return std::make_unique<DarcyForchheimerClosure>(name, dict, form); };
}

}  // namespace

addToRunTimeSelectionTable(ResistanceModel::Table, "Ergun",
    closure("Ergun", {/*alpha*/ 150, /*beta*/ 1.75, /*engelundForm*/ false, /*keuleganCarpenter*/ false}))
addToRunTimeSelectionTable(ResistanceModel::Table, "vanGent",
    closure("vanGent", {/*alpha*/ 1000, /*beta*/ 1.1, /*engelundForm*/ false, /*keuleganCarpenter*/ true}))
addToRunTimeSelectionTable(ResistanceModel::Table, "Engelund",
    closure("Engelund", {/*alpha*/ 780, /*beta*/ 1.8, /*engelundForm*/ true, /*keuleganCarpenter*/ false}))
addToRunTimeSelectionTable(ResistanceModel::Table, "Jensen2014",
    closure("Jensen2014", {/*alpha*/ 500, /*beta*/ 2.0, /*engelundForm*/ false, /*keuleganCarpenter*/ true}))

}  // namespace sphdem
