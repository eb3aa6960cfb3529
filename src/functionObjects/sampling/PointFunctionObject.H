#pragma once
// A function object that measures at a list of points (probes, wave gauges): reads them from
// `key` (at least one), or as OpenFOAM's uniform sets do, nPoints evenly spaced from start to end
// (both included):
//     uniform { start (0.0025 0); end (0.8895 0); nPoints 178; }
// and names them in the file's header as "<label> k (x y)".

#include "FunctionObject.H"

#include "error/FatalError.H"

#include <sstream>

namespace sphdem
{

template<int Dim>
class PointFunctionObject : public FunctionObject<Dim>
{
public:
    PointFunctionObject(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context,
                        const std::string& key, std::string pointLabel)
        : FunctionObject<Dim>(name, dict, context), label_(std::move(pointLabel))
    {
        if (const Dictionary* uniform = dict.findDict("uniform"); uniform && !dict.found(key))
        {
            const Vector<Dim> start = uniform->get<Vector<Dim>>("start"), end = uniform->get<Vector<Dim>>("end");
            const label n = uniform->getChecked<label>("nPoints", [](label k) { return k >= 2; }, "at least 2 points");
            for (label k = 0; k < n; ++k) points_.push_back(start + double(k) / double(n - 1) * (end - start));
            return;
        }
        if (!dict.found(key))
            throw FatalError(dict.file(), dict.line(), this->where(key) + " is missing: expected a list of points, or uniform { start (..); end (..); nPoints N; }");
        points_ = dict.get<std::vector<Vector<Dim>>>(key);
        if (points_.empty()) throw FatalError(dict.find(key)->file, dict.find(key)->line, this->where(key) + ": expected at least one point");
    }

protected:
    std::vector<std::string> describe(const RunState<Dim>&) const override
    {
        std::vector<std::string> lines;
        for (std::size_t k = 0; k < points_.size(); ++k)
        {
            std::ostringstream os;
            os << label_ << ' ' << k << " (" << points_[k].transpose() << ")";
            lines.push_back(os.str());
        }
        return lines;
    }
    const std::vector<Vector<Dim>>& points() const { return points_; }

private:
    std::vector<Vector<Dim>> points_;
    std::string label_;
};

}  // namespace sphdem
