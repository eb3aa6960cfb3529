#pragma once
// The optional `box { min (..); max (..); }` of a function object: only particles inside it
// (faces included) are measured. Absent: everything is inside.

#include "dictionary/Dictionary.H"
#include "error/FatalError.H"
#include "primitives/Vector.H"

#include <sstream>
#include <string>

namespace sphdem
{

template<int Dim>
class SelectionBox
{
public:
    explicit SelectionBox(const Dictionary& dict)
    {
        const Dictionary* box = dict.findDict("box");
        if (!box) return;
        active_ = true;
        lower_ = box->get<Vector<Dim>>("min");
        upper_ = box->get<Vector<Dim>>("max");
        if (((upper_ - lower_).array() <= 0).any())
            throw FatalError(box->file(), box->line(), dict.where("box") + ": expected max above min in every direction");
    }

    bool active() const { return active_; }
    bool contains(const Vector<Dim>& x) const
    {
        return !active_ || (((x - lower_).array() >= 0).all() && ((upper_ - x).array() >= 0).all());
    }
    // " inside the box (min) (max)", or "" without one.
    std::string describe() const
    {
        if (!active_) return "";
        std::ostringstream os;
        os << " inside the box (" << lower_.transpose() << ") (" << upper_.transpose() << ")";
        return os.str();
    }

private:
    bool active_ = false;
    Vector<Dim> lower_ = Vector<Dim>::Zero(), upper_ = Vector<Dim>::Zero();
};

}  // namespace sphdem
