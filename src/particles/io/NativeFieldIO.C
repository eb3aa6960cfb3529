#include "NativeFieldIO.H"
#include "dictionary/DictionaryParser.H"
#include "fileOps/fileOps.H"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <type_traits>
#include <ostream>

namespace sphdem
{

namespace fs = std::filesystem;

namespace
{

template<int Dim>
std::string className(FieldType type)
{
    switch (type)
    {
        case FieldType::scalar: return "scalarField";
        case FieldType::label: return "labelField";
        case FieldType::vector: return Dim == 2 ? "vector2DField" : "vectorField";
    }
    return "";
}

void writeHeader(std::ostream& os, const std::string& cls, const std::string& location, const std::string& object,
                 StreamFormat format)
{
    os << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
          "  sphdem: SPH-DEM solid-liquid flow                                           \n"
          "\\*---------------------------------------------------------------------------*/\n"
       << "FoamFile\n{\n    version     2.0;\n    format      " << (format == StreamFormat::binary ? "binary" : "ascii")
       << ";\n";
    if (format == StreamFormat::binary) os << "    arch        \"LSB;label=64;scalar=64\";\n";
    os << "    class       " << cls << ";\n    location    \"" << location << "\";\n    object      " << object
       << ";\n}\n// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
}

template<class T>
void writeValue(std::ostream& os, const T& v)
{
    if constexpr (std::is_same_v<T, scalar>) os << formatScalar(v);
    else if constexpr (std::is_same_v<T, label>) os << v;
    else
    {
        os << '(';
        for (int k = 0; k < T::RowsAtCompileTime; ++k) os << (k ? " " : "") << formatScalar(v[k]);
        os << ')';
    }
}

template<class T>
void writeData(std::ostream& os, const std::vector<T>& data, StreamFormat format)
{
    os << data.size() << '\n' << '(';
    if (format == StreamFormat::binary)
    {
        // Eigen fixed vectors are plain arrays of doubles, as OpenFOAM's binary vectors.
        os.write(reinterpret_cast<const char*>(data.data()), std::streamsize(data.size() * sizeof(T)));
        os << ")\n";
        return;
    }
    os << '\n';
    for (const T& v : data)
    {
        writeValue(os, v);
        os << '\n';
    }
    os << ")\n";
}

// Header and the position where the data ("N (") starts.
Dictionary readHeader(const std::string& text, const std::string& file, std::size_t& bodyStart)
{
    Tokenizer tok(text, file);
    Token t = tok.next();
    if (!(t.type == Token::Type::Word && t.text == "FoamFile"))
        throw FatalError(file, t.line, "expected the 'FoamFile { ... }' header, found " + t.describe());
    if (!tok.next().isPunctuation('{')) throw FatalError(file, t.line, "expected '{' after FoamFile");
    int depth = 1;
    while (depth > 0)
    {
        t = tok.next();
        if (t.type == Token::Type::EndOfFile) throw FatalError(file, t.line, "the FoamFile header is not closed by '}'");
        if (t.isPunctuation('{')) ++depth;
        if (t.isPunctuation('}')) --depth;
    }
    bodyStart = tok.position();
    const Dictionary d = Dictionary::parse(text.substr(0, bodyStart), file);
    return d.subDict("FoamFile");
}

template<class T>
void readData(const std::string& text, std::size_t start, const std::string& file, StreamFormat format,
              std::vector<T>& out)
{
    const std::string body = text.substr(start);
    Tokenizer b(body, file);
    const Token count = b.next();
    if (count.type != Token::Type::Label || count.label < 0)
        throw FatalError(file, 0, "expected the number of values after the header, found " + count.describe());
    const std::size_t n = std::size_t(count.label);
    out.resize(n);
    if (format == StreamFormat::binary)
    {
        std::size_t p = b.position();
        while (p < body.size() && std::isspace(static_cast<unsigned char>(body[p]))) ++p;
        if (p >= body.size() || body[p] != '(') throw FatalError(file, 0, "expected '(' before the binary data");
        ++p;
        const std::size_t bytes = n * sizeof(T);
        if (p + bytes + 1 > body.size() || body[p + bytes] != ')')
            throw FatalError(file, 0, "binary data is truncated: expected " + std::to_string(n) + " values ("
                                          + std::to_string(bytes) + " bytes)");
        if (n > 0) std::memcpy(static_cast<void*>(out.data()), body.data() + p, bytes);  // an empty set's data() may be null
        return;
    }
    std::vector<Token> tokens;
    for (Token t = b.next(); t.type != Token::Type::EndOfFile; t = b.next()) tokens.push_back(std::move(t));
    ValueReader r(tokens, file, 0, "field data");
    if (r.peek().isPunctuation('{'))  // N{value}
    {
        r.next();
        const T v = r.read<T>();
        r.expectPunctuation('}');
        std::fill(out.begin(), out.end(), v);
        return;
    }
    r.expectPunctuation('(');
    for (std::size_t i = 0; i < n; ++i)
    {
        if (r.peek().isPunctuation(')'))
            throw FatalError(file, r.peek().line, "expected " + std::to_string(n) + " values, found " + std::to_string(i));
        out[i] = r.read<T>();
    }
    if (!r.peek().isPunctuation(')'))
        throw FatalError(file, r.peek().line, "more values than the announced " + std::to_string(n));
    r.next();
    r.expectEnd();
}

// What a value of the field must be, or "" where it is one: finite and below 1e30 in SI units (no
// length, speed, pressure or mass of a case comes near), masses, diameters and densities > 0,
// wall normals of unit length (or zero), wall distances >= 0.
std::string implausible(const std::string& field, scalar v)
{
    if (!std::isfinite(v) || std::abs(v) > 1e30) return "a finite value below 1e30 in SI units";
    if ((field == "mass" || field == "d" || field == "rho") && !(v > 0)) return "a value > 0";
    if (field == "wallDistance" && v < 0) return "a distance >= 0";
    return "";
}

template<int Dim>
std::string implausible(const std::string& field, const Vector<Dim>& v)
{
    if (!v.allFinite() || v.norm() > 1e30) return "finite components below 1e30 in SI units";
    // Zero where the surface has no one direction (inside a thin solid, equally far from two faces).
    if (field == "wallNormal" && std::abs(v.norm() - 1) > 1e-3 && v.norm() != 0) return "a unit normal (or zero)";
    return "";
}

// A damaged binary file (random bytes in it) reads as numbers such as a wall normal of 1e293
// that the run would otherwise go on with: refused as the field is read, naming the particle.
template<class T>
void refuseImplausible(const std::string& field, const std::vector<T>& data, const std::string& file)
{
    for (std::size_t i = 0; i < data.size(); ++i)
    {
        const std::string expected = implausible(field, data[i]);
        if (expected.empty()) continue;
        std::ostringstream os;
        if constexpr (std::is_same_v<T, scalar>) os << data[i];
        else
            for (int k = 0; k < data[i].size(); ++k) os << (k ? ' ' : '(') << data[i][k] << (k + 1 == data[i].size() ? ")" : "");
        throw FatalError(file, 0, "field '" + field + "': value " + std::to_string(i) + " is " + os.str() + ", expected " + expected
                                      + " (a damaged file? write the time again, or continue from an earlier one)");
    }
}

}  // namespace

template<int Dim>
void writeField(const ParticleSet<Dim>& set, const std::string& name, const fs::path& file, const std::string& location,
                StreamFormat format)
{
    const ParticleFieldBase& f = set.fieldBase(name);
    writeFileAtomically(file, [&](std::ostream& os) {
        writeHeader(os, className<Dim>(f.type()), location, name, format);
        switch (f.type())
        {
            case FieldType::scalar: writeData(os, set.template field<scalar>(name), format); break;
            case FieldType::label: writeData(os, set.template field<label>(name), format); break;
            case FieldType::vector: writeData(os, set.template field<Vector<Dim>>(name), format); break;
        }
    }, true);
}

template<int Dim>
void writeParticleSet(const ParticleSet<Dim>& set, const fs::path& setDir, const std::string& location,
                      StreamFormat format)
{
    fs::create_directories(setDir);
    Dictionary props = Dictionary::withHeader("setProperties");
    props.set("kind", std::string(kindName(set.kind())));
    props.set("dimension", label(Dim));
    props.set("size", label(set.size()));
    props.set("nextId", set.nextId());
    if (set.spacing() > 0) props.set("spacing", set.spacing());
    TokenList list{Token::punct('(')};
    for (const std::string& name : set.fieldNames())
    {
        const FieldType type = set.fieldBase(name).type();
        list.push_back(Token::punct('('));
        list.push_back(Token::word(name));
        list.push_back(Token::word(type == FieldType::scalar ? "scalar" : type == FieldType::label ? "label" : "vector"));
        list.push_back(Token::punct(')'));
        writeField(set, name, setDir / name, location, format);
    }
    list.push_back(Token::punct(')'));
    props.set("fields", list);
    props.writeFile(setDir / "setProperties");
}

template<int Dim>
ParticleSet<Dim> readParticleSet(const fs::path& setDir, const std::string& name)
{
    const fs::path propsFile = setDir / "setProperties";
    const Dictionary props = Dictionary::read(propsFile);
    const label dim = props.get<label>("dimension");
    if (dim != Dim)
        throw FatalError(propsFile.string(), props.find("dimension")->line,
                         "entry 'dimension': the case is " + std::to_string(Dim) + "D but this set was written in "
                             + std::to_string(dim) + "D");
    const Entry* kindEntry = props.find("kind");
    ParticleSet<Dim> set(name, kindFromName(props.get<std::string>("kind"), propsFile.string(), kindEntry ? kindEntry->line : 0));
    const label size = props.getChecked<label>("size", [](label s) { return s >= 0; }, "a particle count >= 0");
    set.append(std::size_t(size));
    ValueReader r = props.reader("fields");
    r.expectPunctuation('(');
    while (!r.peek().isPunctuation(')'))
    {
        r.expectPunctuation('(');
        const std::string field = r.readWord();
        const std::string type = r.readWord();
        r.expectPunctuation(')');
        const fs::path file = setDir / field;
        const std::string text = readTextFile(file);
        std::size_t bodyStart = 0;
        const Dictionary header = readHeader(text, file.string(), bodyStart);
        const std::string formatName = header.getOrDefault<std::string>("format", "ascii");
        if (formatName != "ascii" && formatName != "binary")
            throw FatalError(file.string(), header.find("format")->line,
                             "entry 'FoamFile.format': expected ascii or binary, found " + formatName);
        const StreamFormat format = formatName == "binary" ? StreamFormat::binary : StreamFormat::ascii;
        const auto check = [&](std::size_t n) {
            if (n != std::size_t(size))
                throw FatalError(propsFile.string(), props.find("size")->line,
                                 "entry 'size': says " + std::to_string(size) + " particles, but " + file.string() + " holds "
                                     + std::to_string(n) + " values");
        };
        if (type == "scalar")
        {
            auto& d = set.template addField<scalar>(field);
            readData(text, bodyStart, file.string(), format, d);
            check(d.size());
            refuseImplausible(field, d, file.string());
        }
        else if (type == "label")
        {
            auto& d = set.template addField<label>(field);
            readData(text, bodyStart, file.string(), format, d);
            check(d.size());
        }
        else if (type == "vector")
        {
            auto& d = set.template addField<Vector<Dim>>(field);
            readData(text, bodyStart, file.string(), format, d);
            check(d.size());
            refuseImplausible(field, d, file.string());
        }
        else
            throw FatalError(propsFile.string(), 0, "entry 'fields': unknown field type '" + type
                                                        + "' (valid: scalar label vector)");
    }
    set.setNextId(props.get<label>("nextId"));
    if (props.find("spacing")) set.setSpacing(props.getChecked<double>("spacing", [](double s) { return s > 0; }, "a spacing > 0"));
    return set;
}

void writeTimeDirectory(const fs::path& timeDir, const std::function<void(const fs::path&)>& fill)
{
    const fs::path temporary = timeDir.string() + ".tmp";
    fs::remove_all(temporary);
    fs::create_directories(temporary);
    try
    {
        fill(temporary);
    }
    catch (...)
    {
        fs::remove_all(temporary);  // an error, not a kill: leave nothing half-written behind
        throw;
    }
    replaceDirectory(temporary, timeDir);
}

namespace
{
// Every directory of a time but uniform/ is a particle set: one without setProperties is damaged,
// and skipping it would run on without that set (and write times without it). <set>.tmp and
// <set>.old are what an interrupted rewrite of a set (setPorosity) leaves: the next one removes them.
bool isParticleSetDirectory(const fs::directory_entry& item)
{
    const fs::path name = item.path().filename();
    if (!item.is_directory() || name == "uniform" || name.extension() == ".tmp" || name.extension() == ".old") return false;
    if (!fs::exists(item.path() / "setProperties"))
        throw FatalError((item.path() / "setProperties").string(), 0,
                         "not found: every particle set directory holds its setProperties (kind, size, fields)");
    return true;
}
}  // namespace

template<int Dim>
std::vector<ParticleSet<Dim>> readTimeDirectory(const fs::path& timeDir)
{
    std::vector<ParticleSet<Dim>> sets;
    for (const auto& item : fs::directory_iterator(timeDir))
        if (isParticleSetDirectory(item))
            sets.push_back(readParticleSet<Dim>(item.path(), item.path().filename().string()));
    std::sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) { return a.name() < b.name(); });
    return sets;
}

int timeDirectoryDimension(const fs::path& timeDir)
{
    if (!fs::is_directory(timeDir))
        throw FatalError(timeDir.string(), 0, "start time directory not found (run createParticles first)");
    for (const auto& item : fs::directory_iterator(timeDir))
        if (isParticleSetDirectory(item))
            return int(Dictionary::read(item.path() / "setProperties").get<label>("dimension"));
    throw FatalError(timeDir.string(), 0, "holds no particle set (run createParticles first)");
}

template void writeField<2>(const ParticleSet<2>&, const std::string&, const fs::path&, const std::string&, StreamFormat);
template void writeField<3>(const ParticleSet<3>&, const std::string&, const fs::path&, const std::string&, StreamFormat);
template void writeParticleSet<2>(const ParticleSet<2>&, const fs::path&, const std::string&, StreamFormat);
template void writeParticleSet<3>(const ParticleSet<3>&, const fs::path&, const std::string&, StreamFormat);
template ParticleSet<2> readParticleSet<2>(const fs::path&, const std::string&);
template ParticleSet<3> readParticleSet<3>(const fs::path&, const std::string&);
template std::vector<ParticleSet<2>> readTimeDirectory<2>(const fs::path&);
template std::vector<ParticleSet<3>> readTimeDirectory<3>(const fs::path&);

}  // namespace sphdem
