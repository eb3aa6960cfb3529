#include "WallBoundary.H"
#include "error/FatalError.H"

namespace sphdem
{

template<int Dim>
WallBoundary<Dim>::WallBoundary(const ParticleSet<Dim>* walls, WallCondition condition, double spacing)
    : walls_(walls), noSlip_(condition == WallCondition::noSlip), dx_(spacing)
{
    if (!walls) return;
    for (const char* f : {"wallNormal", "wallDistance"})
        if (!walls->hasField(f)) throw FatalError("wall set '" + walls->name() + "' has no field '" + f + "'");
    normal_ = &walls->template field<Vector<Dim>>("wallNormal");
    distance_ = &walls->template field<scalar>("wallDistance");
}

template class WallBoundary<2>;
template class WallBoundary<3>;

}  // namespace sphdem
