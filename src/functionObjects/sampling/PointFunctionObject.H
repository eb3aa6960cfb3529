#pragma once
// A function object that measures at a list of points (probes, wave gauges): reads them from
// `key` (at least one) and names them in the file's header as "<label> k (x y)".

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
                        const std::string& key, std::string label)
        : FunctionObject<Dim>(name, dict, context), points_(dict.get<std::vector<Vector<Dim>>>(key)), label_(std::move(label))
    {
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
