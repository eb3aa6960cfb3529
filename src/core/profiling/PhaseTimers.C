#include "PhaseTimers.H"

#include <iomanip>
#include <ostream>

namespace sphdem
{

std::size_t PhaseTimers::phase(const std::string& name)
{
    for (std::size_t i = 0; i < phases_.size(); ++i)
        if (phases_[i].name == name) return i;
    phases_.push_back({name, 0, 0});
    return phases_.size() - 1;
}

double PhaseTimers::seconds(const std::string& name) const
{
    for (const Phase& p : phases_)
        if (p.name == name) return p.seconds;
    return 0;
}

void PhaseTimers::report(std::ostream& os, double total) const
{
    os << "\nWall time per phase\n"
       << "    " << std::left << std::setw(24) << "phase" << std::right << std::setw(12) << "seconds"
       << std::setw(9) << "share" << std::setw(12) << "calls" << '\n';
    double accounted = 0;
    for (const Phase& p : phases_)
    {
        accounted += p.seconds;
        os << "    " << std::left << std::setw(24) << p.name << std::right << std::fixed << std::setprecision(3)
           << std::setw(12) << p.seconds << std::setw(8) << std::setprecision(1)
           << (total > 0 ? 100 * p.seconds / total : 0.0) << '%' << std::setw(12) << p.calls << '\n';
    }
    os << "    " << std::left << std::setw(24) << "other" << std::right << std::fixed << std::setprecision(3)
       << std::setw(12) << std::max(0.0, total - accounted) << '\n'
       << "    " << std::left << std::setw(24) << "total" << std::right << std::setw(12) << total << '\n';
    os << std::defaultfloat;
}

}  // namespace sphdem
