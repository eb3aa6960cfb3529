#include "Inlets.H"

#include "dictionary/Dictionary.H"
#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"
#include "primitives/NumberText.H"

#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

namespace sphdem
{

namespace fs = std::filesystem;

template<int Dim>
Inlets<Dim> Inlets<Dim>::read(const fs::path& caseDir, double dx, double R, double rho, const Vector<Dim>& gravity)
{
    Inlets inlets;
    inlets.dx_ = dx, inlets.R_ = R, inlets.rho_ = rho, inlets.gravity_ = gravity;
    const fs::path file = caseDir / "constant" / "openBoundaries";
    if (!fs::exists(file)) return inlets;
    const Dictionary dict = Dictionary::read(file);
    const Dictionary* list = dict.findDict("inlets");
    if (!list) return inlets;
    for (const Entry& e : list->entries())
    {
        const std::string where = list->where(e.keyword());
        if (!e.isDict())
            throw FatalError(e.file, e.line, where + ": expected an inlet dictionary (<name> { type level; buffer { min (..); max (..); } ... })");
        const Dictionary& d = e.dict();
        d.warnUnknownKeys({"type", "buffer", "direction", "level", "velocity"});
        Zone z;
        z.name = e.keyword();
        z.type = selectNamed<Type>(d, "type", {{"velocity", Type::velocity}, {"level", Type::level}}, "inlet");
        const Dictionary& box = d.subDict("buffer");
        z.lower = box.get<Vector<Dim>>("min");
        z.upper = box.get<Vector<Dim>>("max");
        if (!(z.upper.array() > z.lower.array()).all()) box.reader("max").fail("expected max > min in every component");
        const Vector<Dim> direction = d.get<Vector<Dim>>("direction");
        int nonZero = 0;
        for (int k = 0; k < Dim; ++k)
            if (direction[k] != 0) ++nonZero, z.axis = k, z.sign = direction[k] > 0 ? 1 : -1;
        if (nonZero != 1) d.reader("direction").fail(std::string("expected an axis direction such as ") + (Dim == 2 ? "(1 0) or (0 -1)" : "(1 0 0) or (0 -1 0)"));
        z.plane = z.sign > 0 ? z.upper[z.axis] : z.lower[z.axis];
        z.depth = z.upper[z.axis] - z.lower[z.axis];
        // The water beside the plane must see buffer water over its whole support, and not the
        // rearmost layer, which has nothing behind it (it counts as free surface, p = 0) and
        // moves up to a spacing towards the plane before the next one enters.
        if (z.depth < R + dx - 1e-9 * dx)
            throw FatalError(box.file(), box.line(), where + ".buffer: the buffer is " + numberText(z.depth)
                             + " m deep along the direction; expected at least the kernel support plus a spacing, "
                             + numberText(R + dx) + " m");
        const double top = inlets.highestCorner(z);
        if (z.type == Type::velocity) z.speed = d.getChecked<double>("velocity", [](double v) { return v > 0; }, "a speed > 0 [m/s]");
        // Filled only inside the box: a level above it would hold a pressure with no water for it.
        const auto withinBox = [top](double level) { return level <= top + 1e-12; };
        const std::string expected = "a level no higher than the buffer's top, " + numberText(top) + " m";
        z.level = z.type == Type::level ? d.getChecked<double>("level", withinBox, expected)
                                        : d.getCheckedOrDefault<double>("level", top, withinBox, expected);
        inlets.fillCrossSection(z);
        bool belowLevel = false;
        for (const Vector<Dim>& x : z.crossSection) belowLevel = belowLevel || inlets.height(x - z.sign * 0.5 * dx * Vector<Dim>::Unit(z.axis)) < z.level;
        if (!belowLevel)
            throw FatalError(e.file, e.line, where + ": no particle of the buffer lies below the level " + numberText(z.level) + " m");
        inlets.zones_.push_back(std::move(z));
    }
    return inlets;
}

template<int Dim>
double Inlets<Dim>::highestCorner(const Zone& z) const
{
    double top = -std::numeric_limits<double>::max();
    for (int corner = 0; corner < (1 << Dim); ++corner)
    {
        Vector<Dim> x;
        for (int k = 0; k < Dim; ++k) x[k] = (corner >> k) & 1 ? z.upper[k] : z.lower[k];
        top = std::max(top, height(x));
    }
    return top;
}

template<int Dim>
void Inlets<Dim>::fillCrossSection(Zone& z) const
{
    // Cell centres of the box's cross-section at spacing dx, on the plane.
    std::array<long, Dim> n{};
    long points = 1;
    for (int k = 0; k < Dim; ++k)
        if (k != z.axis) n[std::size_t(k)] = long(std::floor((z.upper[k] - z.lower[k]) / dx_ + 0.5)), points *= n[std::size_t(k)];
    for (long q = 0; q < points; ++q)
    {
        Vector<Dim> x;
        long rest = q;
        for (int k = 0; k < Dim; ++k)
        {
            if (k == z.axis) { x[k] = z.plane; continue; }
            x[k] = z.lower[k] + (double(rest % n[std::size_t(k)]) + 0.5) * dx_;
            rest /= n[std::size_t(k)];
        }
        z.crossSection.push_back(x);
    }
}

template<int Dim>
Vector<Dim> Inlets<Dim>::normal(const Zone& z) const
{
    return z.sign * Vector<Dim>::Unit(z.axis);
}

template<int Dim>
bool Inlets<Dim>::inBuffer(const Zone& z, const Vector<Dim>& x) const
{
    const double s = behindPlane(z, x);
    if (s >= 0 || s < -z.depth) return false;
    for (int k = 0; k < Dim; ++k)
        if (k != z.axis && (x[k] < z.lower[k] || x[k] > z.upper[k])) return false;
    return true;
}

template<int Dim>
double Inlets<Dim>::height(const Vector<Dim>& x) const
{
    const double g = gravity_.norm();
    return g > 0 ? -x.dot(gravity_) / g : x[Dim - 1];
}

template<int Dim>
double Inlets<Dim>::inflowVelocity(const Zone& z, const ParticleSet<Dim>& water) const
{
    // The mean normal velocity of the flow's water within a kernel support of the plane, across
    // the buffer and below its level; never negative (an inlet does not take water back).
    const auto& tag = water.template field<label>("inlet");
    const auto& u = water.template field<Vector<Dim>>("U");
    const Vector<Dim> n = normal(z);
    double sum = 0;
    long count = 0;
    for (std::size_t a = 0; a < water.size(); ++a)
    {
        const Vector<Dim>& x = water.position()[a];
        if (tag[a] != 0 || height(x) >= z.level) continue;
        const double s = behindPlane(z, x);
        if (s < 0 || s > R_) continue;
        bool across = true;
        for (int k = 0; k < Dim; ++k)
            if (k != z.axis && (x[k] < z.lower[k] || x[k] > z.upper[k])) across = false;
        if (across) sum += u[a].dot(n), ++count;
    }
    return count ? std::max(0.0, sum / double(count)) : 0.0;
}

template<int Dim>
void Inlets<Dim>::addLayer(ParticleSet<Dim>& water, std::size_t zone, double s)
{
    const Zone& z = zones_[zone];
    std::vector<Vector<Dim>> layer;
    for (const Vector<Dim>& c : z.crossSection)
    {
        Vector<Dim> x = c;
        x[z.axis] += z.sign * s;
        if (height(x) < z.level) layer.push_back(x);
    }
    const std::size_t first = water.append(layer.size());
    auto& m = water.template field<scalar>("mass");
    auto& u = water.template field<Vector<Dim>>("U");
    auto& p = water.template field<scalar>("p");
    auto& tag = water.template field<label>("inlet");
    std::vector<scalar>* eps = water.hasField("porosity") ? &water.template field<scalar>("porosity") : nullptr;
    for (std::size_t k = 0; k < layer.size(); ++k)
    {
        const std::size_t a = first + k;
        water.position()[a] = layer[k];
        m[a] = rho_ * std::pow(dx_, Dim);
        u[a] = z.velocity * normal(z);
        p[a] = hydrostaticPressure(z, layer[k]);
        tag[a] = label(zone + 1);
        if (eps) (*eps)[a] = 1;  // the buffer is clear water
    }
}

template<int Dim>
void Inlets<Dim>::feed(ParticleSet<Dim>& water)
{
    if (zones_.empty()) return;
    if (!water.hasField("inlet")) water.template addField<label>("inlet", 0);
    for (Zone& z : zones_) z.enteredLast = z.returnedLast = 0, z.massLast = z.massReturnedLast = 0;
    releaseAndTakeBack(water);
    addLayers(water);
    filled_ = true;
    imposeBuffers(water);
}

template<int Dim>
void Inlets<Dim>::releaseAndTakeBack(ParticleSet<Dim>& water)
{
    // Buffer water past its plane joins the flow; the flow's water inside a buffer leaves (at the
    // first feed: the water the case was made with there, which the buffer replaces).
    auto& tag = water.template field<label>("inlet");
    const auto& m = water.template field<scalar>("mass");
    std::vector<char> keep(water.size(), 1);
    std::size_t removed = 0, replacedCount = 0;
    double replaced = 0;
    // A buffer that exists (a restart's) takes water back; one still to be filled replaces it.
    std::vector<char> buffered(zones_.size(), filled_ ? 1 : 0);
    for (std::size_t a = 0; a < water.size() && !filled_; ++a)
        if (tag[a] > 0 && std::size_t(tag[a]) <= zones_.size()) buffered[std::size_t(tag[a] - 1)] = 1;
    for (std::size_t a = 0; a < water.size(); ++a)
    {
        const Vector<Dim>& x = water.position()[a];
        if (tag[a] > 0)
        {
            if (std::size_t(tag[a]) > zones_.size())
                throw FatalError("water particle id " + std::to_string(water.id()[a]) + " belongs to inlet buffer "
                                 + std::to_string(tag[a]) + " (field 'inlet'), but constant/openBoundaries has "
                                 + std::to_string(zones_.size()) + " inlet(s): restart with the inlets the run was made with");
            Zone& z = zones_[std::size_t(tag[a] - 1)];
            if (behindPlane(z, x) >= 0) tag[a] = 0, ++z.enteredLast, z.massLast += m[a];
            continue;
        }
        for (std::size_t k = 0; k < zones_.size(); ++k)
            if (inBuffer(zones_[k], x))
            {
                keep[a] = 0, ++removed;
                if (buffered[k]) ++zones_[k].returnedLast, zones_[k].massReturnedLast += m[a];
                else ++replacedCount, replaced += m[a];
                break;
            }
    }
    if (removed) water.keep(keep);
    if (replacedCount)
        std::cout << "Inlets: " << replacedCount << " water particles (" << replaced << " kg) inside the buffers replaced by their lattices\n";
}

template<int Dim>
void Inlets<Dim>::addLayers(ParticleSet<Dim>& water)
{
    // New layers behind the rearmost one while they fit in the buffer (all of them in an empty one).
    for (std::size_t k = 0; k < zones_.size(); ++k)
    {
        Zone& z = zones_[k];
        z.velocity = z.type == Type::velocity ? z.speed : inflowVelocity(z, water);
        double rear = 0.5 * dx_;
        const auto& tags = water.template field<label>("inlet");
        for (std::size_t a = 0; a < water.size(); ++a)
            if (tags[a] == label(k + 1)) rear = std::min(rear, behindPlane(z, water.position()[a]));
        while (rear - dx_ >= -z.depth - 1e-6 * dx_)
        {
            rear -= dx_;
            addLayer(water, k, rear);
        }
        z.massTotal += z.massLast - z.massReturnedLast;
    }
}

template<int Dim>
void Inlets<Dim>::imposeBuffers(const ParticleSet<Dim>& water)
{
    // What the solver takes as given: the buffers' velocity and hydrostatic pressure.
    const std::size_t n = water.size();
    const auto& tags = water.template field<label>("inlet");
    imposed_.imposed.assign(n, 0);
    imposed_.velocity.assign(n, Vector<Dim>::Zero());
    imposed_.pressure.assign(n, 0.0);
    for (std::size_t a = 0; a < n; ++a)
        if (tags[a] > 0)
        {
            const Zone& z = zones_[std::size_t(tags[a] - 1)];
            imposed_.imposed[a] = 1;
            imposed_.velocity[a] = z.velocity * normal(z);
            imposed_.pressure[a] = hydrostaticPressure(z, water.position()[a]);
        }
}

template<int Dim>
double Inlets<Dim>::massIn() const
{
    double total = 0;
    for (const Zone& z : zones_) total += z.massTotal;
    return total;
}

template<int Dim>
void Inlets<Dim>::report(std::ostream& os) const
{
    os << "Inlets:";
    for (const Zone& z : zones_)
    {
        os << ' ' << z.name << ' ' << z.enteredLast << " particles, " << z.massLast << " kg (total " << z.massTotal
           << " kg) at " << z.velocity << " m/s";
        if (z.returnedLast) os << ", " << z.returnedLast << " returned (" << z.massReturnedLast << " kg)";
    }
    os << '\n';
}

template<int Dim>
std::string Inlets<Dim>::summary() const
{
    std::ostringstream os;
    os << "Inlets (constant/openBoundaries):";
    for (const Zone& z : zones_)
    {
        os << ' ' << z.name << " (";
        if (z.type == Type::velocity) os << "velocity " << z.speed << " m/s, depth to ";
        else os << "held at ";
        os << "level " << z.level << " m, " << long(std::floor(z.depth / dx_ + 0.5)) << " layers)";
    }
    return os.str();
}

template class Inlets<2>;
template class Inlets<3>;

}  // namespace sphdem
