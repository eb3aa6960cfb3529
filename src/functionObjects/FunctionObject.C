#include "FunctionObject.H"

#include "error/FatalError.H"
#include "runTimeSelection/RunTimeSelection.H"

#include <cmath>
#include <iomanip>

namespace sphdem
{

namespace fs = std::filesystem;

template<int Dim>
FunctionObject<Dim>::FunctionObject(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context)
    : name_(name), dict_(dict), scope_(dict.scopedName()), file_(context.caseDir / "postProcessing" / name / context.startTimeName / (name + ".dat"))
{
    control_ = selectNamedOrDefault<WriteControl>(dict, "writeControl",
        {{"timeStep", WriteControl::timeStep}, {"writeTime", WriteControl::writeTime}, {"runTime", WriteControl::runTime},
         {"adjustableRunTime", WriteControl::runTime}, {"onEnd", WriteControl::onEnd}},
        "writeControl", WriteControl::timeStep);
    if (control_ == WriteControl::timeStep)
        interval_ = double(dict.getCheckedOrDefault<label>("writeInterval", 1, [](label n) { return n >= 1; }, "a number of steps >= 1"));
    else if (control_ == WriteControl::runTime)
        interval_ = dict.getChecked<double>("writeInterval", [](double t) { return t > 0; }, "an interval of simulated time > 0 [s]");
}

template<int Dim>
bool FunctionObject<Dim>::due(const RunState<Dim>& s) const
{
    switch (control_)
    {
        case WriteControl::timeStep: return s.timeIndex % long(interval_) == 0;
        case WriteControl::writeTime: return s.writeTime;
        case WriteControl::onEnd: return s.lastStep;
        case WriteControl::runTime: return runTimeInterval(s) > lastInterval_;
    }
    return false;
}

template<int Dim>
long FunctionObject<Dim>::runTimeInterval(const RunState<Dim>& s) const
{
    // Every interval from the first step on (a little slack: 100.0000001 / 0.1 is 1000).
    return long(std::floor(s.time / interval_ + 1e-6));
}

template<int Dim>
void FunctionObject<Dim>::execute(const RunState<Dim>& s)
{
    if (!due(s)) return;
    if (control_ == WriteControl::runTime) lastInterval_ = runTimeInterval(s);
    if (!out_.is_open())
    {
        // Opened at the first measurement, so a run that stops before its first step leaves an
        // earlier run's file alone.
        fs::create_directories(file_.parent_path());
        out_.open(file_);
        if (!out_) throw FatalError(file_.string(), 0, "function object '" + name_ + "': cannot write this file");
        out_ << "# " << dict_.get<std::string>("type") << " " << name_ << '\n';
        for (const std::string& line : describe(s)) out_ << "# " << line << '\n';
        const std::vector<std::string> names = columns(s);
        nColumns_ = names.size();
        out_ << "# Time";
        for (const std::string& c : names) out_ << '\t' << c;
        out_ << '\n' << std::setprecision(9);
    }
    const std::vector<double> values = measure(s);
    out_ << s.time;
    for (std::size_t k = 0; k < nColumns_; ++k) out_ << '\t' << (k < values.size() ? values[k] : std::nan(""));
    out_ << '\n' << std::flush;
}

template<int Dim>
std::vector<std::string> FunctionObject<Dim>::names()
{
    return Table::names();
}

template<int Dim>
std::unique_ptr<FunctionObject<Dim>> FunctionObject<Dim>::New(const std::string& name, const Dictionary& dict,
                                                             const FunctionObjectContext& context)
{
    return Table::New("function object", dict, "type", name, dict, context);
}

template class FunctionObject<2>;
template class FunctionObject<3>;
// The one instance of each dimension's table (FunctionObject.H declares them extern).
template class RunTimeSelectionTable<FunctionObject<2>, const std::string&, const Dictionary&, const FunctionObjectContext&>;
template class RunTimeSelectionTable<FunctionObject<3>, const std::string&, const Dictionary&, const FunctionObjectContext&>;

}  // namespace sphdem
