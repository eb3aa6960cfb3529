#include "VTKWriter.H"
#include "fileOps/fileOps.H"

#include <cmath>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkLZ4DataCompressor.h>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>

namespace sphdem
{

namespace fs = std::filesystem;

namespace
{

// The particles as points, each also a vertex cell, so that ParaView renders them (Points,
// Point Gaussian, Glyphs).
template<int Dim>
void addParticlePoints(const ParticleSet<Dim>& set, vtkPolyData& poly)
{
    const std::size_t n = set.size();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(vtkIdType(n));
    const auto& x = set.position();
    for (std::size_t i = 0; i < n; ++i)
    {
        double p[3] = {0, 0, 0};
        for (int k = 0; k < Dim; ++k) p[k] = x[i][k];
        points->SetPoint(vtkIdType(i), p);
    }
    poly.SetPoints(points);
    vtkNew<vtkCellArray> vertices;
    vertices->AllocateExact(vtkIdType(n), vtkIdType(n));
    for (std::size_t i = 0; i < n; ++i)
    {
        const vtkIdType id = vtkIdType(i);
        vertices->InsertNextCell(1, &id);
    }
    poly.SetVerts(vertices);
}

// Field `name` as a point array: labels as 64-bit integers, scalars as doubles, vectors as three
// components (z = 0 in 2D).
template<int Dim>
void addFieldArray(const ParticleSet<Dim>& set, const std::string& name, vtkPolyData& poly)
{
    const std::size_t n = set.size();
    const FieldType type = set.fieldBase(name).type();
    if (type == FieldType::label)
    {
        vtkNew<vtkTypeInt64Array> a;
        a->SetName(name.c_str());
        a->SetNumberOfValues(vtkIdType(n));
        const auto& d = set.template field<label>(name);
        for (std::size_t i = 0; i < n; ++i) a->SetValue(vtkIdType(i), d[i]);
        poly.GetPointData()->AddArray(a);
        return;
    }
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    if (type == FieldType::scalar)
    {
        a->SetNumberOfValues(vtkIdType(n));
        const auto& d = set.template field<scalar>(name);
        for (std::size_t i = 0; i < n; ++i) a->SetValue(vtkIdType(i), d[i]);
    }
    else
    {
        a->SetNumberOfComponents(3);
        a->SetNumberOfTuples(vtkIdType(n));
        const auto& d = set.template field<Vector<Dim>>(name);
        for (std::size_t i = 0; i < n; ++i)
        {
            double v[3] = {0, 0, 0};
            for (int k = 0; k < Dim; ++k) v[k] = d[i][k];
            a->SetTuple(vtkIdType(i), v);
        }
    }
    poly.GetPointData()->AddArray(a);
}

// Written beside `file` and renamed, so that a reader never sees half a file.
void writePolyData(vtkPolyData& poly, const fs::path& file)
{
    fs::create_directories(file.parent_path());
    const fs::path temporary = file.string() + ".tmp";
    vtkNew<vtkXMLPolyDataWriter> writer;
    vtkNew<vtkLZ4DataCompressor> compressor;  // a third of zlib's time for files a fifth larger (ParaView 5.5 and later read it)
    writer->SetCompressor(compressor);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();  // raw binary: smaller and faster than base64
    writer->SetFileName(temporary.c_str());
    writer->SetInputData(&poly);
    if (writer->Write() != 1) throw FatalError(temporary.string(), 0, "VTK could not write this file (disk full?)");
    fs::rename(temporary, file);
}

}  // namespace

template<int Dim>
void writeVTP(const ParticleSet<Dim>& set, const fs::path& file, const std::vector<std::string>& fields)
{
    vtkNew<vtkPolyData> poly;
    addParticlePoints(set, *poly);
    for (const std::string& name : set.fieldNames())
    {
        if (name == "position") continue;
        if (!fields.empty() && std::find(fields.begin(), fields.end(), name) == fields.end()) continue;
        addFieldArray(set, name, *poly);
    }
    writePolyData(*poly, file);
}

template<int Dim>
void writePVTP(const ParticleSet<Dim>& set, const fs::path& file, const std::vector<std::string>& pieces)
{
    // The arrays as writeVTP writes them: labels Int64, scalars Float64, vectors 3 x Float64.
    writeFileAtomically(file, [&](std::ostream& os) {
        os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PPolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           << "  <PPolyData GhostLevel=\"0\">\n    <PPointData>\n";
        for (const std::string& name : set.fieldNames())
        {
            if (name == "position") continue;
            const FieldType type = set.fieldBase(name).type();
            os << "      <PDataArray type=\"" << (type == FieldType::label ? "Int64" : "Float64") << "\" Name=\"" << name << '"'
               << (type == FieldType::vector ? " NumberOfComponents=\"3\"" : "") << "/>\n";
        }
        os << "    </PPointData>\n    <PPoints>\n      <PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n    </PPoints>\n";
        for (const std::string& piece : pieces) os << "    <Piece Source=\"" << piece << "\"/>\n";
        os << "  </PPolyData>\n</VTKFile>\n";
    });
}

PVDSeries::PVDSeries(fs::path pvdFile, double restartTime) : file_(std::move(pvdFile))
{
    if (!fs::exists(file_)) return;
    // Keep the datasets written up to the restart time (its own is the state the run starts from;
    // the run writes only later times).
    std::ifstream in(file_);
    const std::regex dataset(R"re(<DataSet\s+timestep="([^"]+)"[^>]*file="([^"]+)")re");
    std::string line;
    while (std::getline(in, line))
    {
        std::smatch m;
        if (std::regex_search(line, m, dataset))
        {
            const double t = std::stod(m[1]);
            if (t < restartTime + 1e-12 * std::max(1.0, std::abs(restartTime))) entries_.emplace_back(t, m[2]);
        }
    }
}

void PVDSeries::add(double time, const std::string& relativeFile)
{
    // A time written again (the start time of a restart, or a time sphdemToVTK converts anew)
    // replaces its dataset; the series stays in time order.
    const double tolerance = 1e-12 * std::max(1.0, std::abs(time));
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [&](const auto& e) { return std::abs(e.first - time) <= tolerance; }),
                   entries_.end());
    entries_.insert(std::upper_bound(entries_.begin(), entries_.end(), time, [](double t, const auto& e) { return t < e.first; }),
                    {time, relativeFile});
    write();
}

void PVDSeries::write() const
{
    writeFileAtomically(file_, [&](std::ostream& os) {
        os << "<?xml version=\"1.0\"?>\n"
           << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
        for (const auto& [t, f] : entries_)
            os << "    <DataSet timestep=\"" << std::setprecision(17) << t << "\" group=\"\" part=\"0\" file=\"" << f << "\"/>\n";
        os << "  </Collection>\n</VTKFile>\n";
    });
}

template void writeVTP<2>(const ParticleSet<2>&, const fs::path&, const std::vector<std::string>&);
template void writeVTP<3>(const ParticleSet<3>&, const fs::path&, const std::vector<std::string>&);
template void writePVTP<2>(const ParticleSet<2>&, const fs::path&, const std::vector<std::string>&);
template void writePVTP<3>(const ParticleSet<3>&, const fs::path&, const std::vector<std::string>&);

}  // namespace sphdem
