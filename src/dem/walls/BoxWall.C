#include "BoxWall.H"

#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <sstream>

namespace sphdem
{

template<int Dim>
BoxWall<Dim>::BoxWall(const std::string& name, const Dictionary& dict) : Wall<Dim>(name, dict)
{
    dict.warnUnknownKeys({"type", "min", "max", "side", "motion", "grainWall"});
    min_ = dict.get<Vector<Dim>>("min");
    max_ = dict.get<Vector<Dim>>("max");
    if (!(max_.array() > min_.array()).all())
        throw FatalError(dict.file(), dict.find("max")->line, dict.where("max") + ": expected max > min in every direction");
    grainsInside_ = selectNamedOrDefault<bool>(dict, "side", {{"inside", true}, {"outside", false}}, "box side", true);
}

template<int Dim>
std::string BoxWall<Dim>::describe() const
{
    std::ostringstream os;
    os << "box (" << min_.transpose() << ") to (" << max_.transpose() << "), grains " << (grainsInside_ ? "inside" : "outside");
    return os.str();
}

template<int Dim>
void BoxWall<Dim>::collectAtRest(const std::vector<Vector<Dim>>& x, const std::vector<double>& r,
                                 const Vector<Dim>& shift, double margin, std::vector<WallContact<Dim>>& out) const
{
    const Vector<Dim> lo = min_ + shift, hi = max_ + shift;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        if (grainsInside_)
        {
            // One plane per face; feature 2k is the min face, 2k+1 the max face of direction k.
            for (int k = 0; k < Dim; ++k)
            {
                Vector<Dim> n = Vector<Dim>::Zero();
                const double below = r[i] - (x[i][k] - lo[k]), above = r[i] - (hi[k] - x[i][k]);
                if (below > -margin)
                {
                    n[k] = -1;
                    out.push_back({unsigned(i), 2 * k, n, below});
                }
                if (above > -margin)
                {
                    n[k] = 1;
                    out.push_back({unsigned(i), 2 * k + 1, n, above});
                }
            }
            continue;
        }
        const Vector<Dim> closest = x[i].cwiseMax(lo).cwiseMin(hi);
        const Vector<Dim> d = closest - x[i];
        const double dist = d.norm();
        if (dist > 0)
        {
            if (dist < r[i] + margin) out.push_back({unsigned(i), 0, d / dist, r[i] - dist});
            continue;
        }
        // Centre inside the block (a deep overlap): push out through the nearest face.
        int face = 0;
        double depth = 1e300, sign = 1;
        for (int k = 0; k < Dim; ++k)
        {
            if (x[i][k] - lo[k] < depth) depth = x[i][k] - lo[k], face = k, sign = 1;
            if (hi[k] - x[i][k] < depth) depth = hi[k] - x[i][k], face = k, sign = -1;
        }
        Vector<Dim> n = Vector<Dim>::Zero();
        n[face] = sign;
        out.push_back({unsigned(i), 0, n, r[i] + depth});
    }
}

template class BoxWall<2>;
template class BoxWall<3>;

addToRunTimeSelectionTable(Wall<2>::Table, "box", &Wall<2>::constructWithoutCase<BoxWall<2>>)
addToRunTimeSelectionTable(Wall<3>::Table, "box", &Wall<3>::constructWithoutCase<BoxWall<3>>)

}  // namespace sphdem
