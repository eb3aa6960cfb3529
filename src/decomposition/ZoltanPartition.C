#include "ZoltanPartition.H"
#include "error/FatalError.H"
#include "parallel/MpiSingleton.H"

#include <zoltan.h>

#include <limits>
#include <memory>
#include <string>

namespace sphdem
{

namespace
{

template<int Dim>
struct Points
{
    const std::vector<Vector<Dim>>& x;
    const std::vector<double>& w;
    std::size_t firstId = 0;  // across processes: the points of the lower ranks before
};

// Zoltan's query functions: the objects are the points, their global id is their index (after
// the lower ranks' points).
template<int Dim>
int count(void* data, int* ierr)
{
    *ierr = ZOLTAN_OK;
    return int(static_cast<Points<Dim>*>(data)->x.size());
}

template<int Dim>
void list(void* data, int, int, ZOLTAN_ID_PTR gids, ZOLTAN_ID_PTR lids, int weightDim, float* weights, int* ierr)
{
    const auto& p = *static_cast<Points<Dim>*>(data);
    for (std::size_t i = 0; i < p.x.size(); ++i)
    {
        gids[i] = ZOLTAN_ID_TYPE(p.firstId + i);
        lids[i] = ZOLTAN_ID_TYPE(i);
        if (weightDim > 0) weights[i] = float(p.w[i]);
    }
    *ierr = ZOLTAN_OK;
}

template<int Dim>
int dimension(void*, int* ierr)
{
    *ierr = ZOLTAN_OK;
    return Dim;
}

template<int Dim>
void coordinates(void* data, int, int, int n, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR lids, int, double* out, int* ierr)
{
    const auto& p = *static_cast<Points<Dim>*>(data);
    for (int k = 0; k < n; ++k)
        for (int d = 0; d < Dim; ++d) out[Dim * k + d] = p.x[lids[k]][d];
    *ierr = ZOLTAN_OK;
}

void set(Zoltan_Struct* z, const std::string& name, const std::string& value)
{
    if (Zoltan_Set_Param(z, name.c_str(), value.c_str()) != ZOLTAN_OK)
        throw FatalError("Zoltan refused its parameter " + name + " = " + value);
}

template<int Dim>
std::unique_ptr<Zoltan_Struct, ZoltanDeleter> configure(Points<Dim>& points, const DecompositionSettings& s, MPI_Comm comm)
{
    std::unique_ptr<Zoltan_Struct, ZoltanDeleter> z(Zoltan_Create(comm));
    if (!z) throw FatalError("Zoltan could not create a partitioner");
    set(z.get(), "DEBUG_LEVEL", "0");
    set(z.get(), "NUM_GID_ENTRIES", "1");
    set(z.get(), "NUM_LID_ENTRIES", "1");
    set(z.get(), "OBJ_WEIGHT_DIM", "1");
    set(z.get(), "NUM_GLOBAL_PARTS", std::to_string(s.subdomains));
    set(z.get(), "RETURN_LISTS", "PARTS");
    set(z.get(), "IMBALANCE_TOL", std::to_string(s.imbalanceTolerance));
    for (const auto& [name, value] : s.method->zoltanParameters()) set(z.get(), name, value);
    Zoltan_Set_Num_Obj_Fn(z.get(), &count<Dim>, &points);
    Zoltan_Set_Obj_List_Fn(z.get(), &list<Dim>, &points);
    Zoltan_Set_Num_Geom_Fn(z.get(), &dimension<Dim>, &points);
    Zoltan_Set_Geom_Multi_Fn(z.get(), &coordinates<Dim>, &points);
    return z;
}

void initialiseZoltan()
{
    ensureMpiInitialised("Zoltan");
    static const bool initialised = [] {
        float version = 0;
        return Zoltan_Initialize(0, nullptr, &version) == ZOLTAN_OK;
    }();
    if (!initialised) throw FatalError("Zoltan could not be initialised");
}

// Zoltan's partition of the points it was configured with; with `parts`, the part of each (the
// export lists of RETURN_LISTS PARTS hold every point).
void runPartition(Zoltan_Struct* z, std::vector<int>* parts, const DecompositionSettings& settings, const std::string& where)
{
    int changes = 0, gidEntries = 0, lidEntries = 0, nImport = 0, nExport = 0;
    ZOLTAN_ID_PTR importGids = nullptr, importLids = nullptr, exportGids = nullptr, exportLids = nullptr;
    int *importProcs = nullptr, *importParts = nullptr, *exportProcs = nullptr, *exportParts = nullptr;
    const int rc = Zoltan_LB_Partition(z, &changes, &gidEntries, &lidEntries, &nImport, &importGids, &importLids, &importProcs,
                                       &importParts, &nExport, &exportGids, &exportLids, &exportProcs, &exportParts);
    const bool ok = rc == ZOLTAN_OK || rc == ZOLTAN_WARN;
    if (ok && parts)
        for (int k = 0; k < nExport; ++k) (*parts)[exportLids[k]] = exportParts[k];
    Zoltan_LB_Free_Part(&importGids, &importLids, &importProcs, &importParts);
    Zoltan_LB_Free_Part(&exportGids, &exportLids, &exportProcs, &exportParts);
    if (!ok)
        throw FatalError(settings.file.string(), 0, "Zoltan's " + settings.methodName + " partition" + where + " failed (code "
                                                        + std::to_string(rc) + ")");
}

}  // namespace

void ZoltanDeleter::operator()(Zoltan_Struct* z) const
{
    Zoltan_Destroy(&z);
}

template<int Dim>
void ZoltanRegions<Dim>::partition(const std::vector<Vector<Dim>>& x, const std::vector<double>& w)
{
    initialiseZoltan();
    unsigned long count = x.size(), before = 0;
    MPI_Exscan(&count, &before, 1, MPI_UNSIGNED_LONG, MPI_SUM, MPI_COMM_WORLD);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    // (Zoltan keeps the query functions' pointer to `points`, but only Zoltan_LB_Partition calls
    // them: owner() and owners() read the kept cuts.)
    Points<Dim> points{x, w, rank == 0 ? 0 : before};
    zoltan_ = configure(points, settings_, MPI_COMM_WORLD);
    set(zoltan_.get(), "KEEP_CUTS", "1");  // the cuts answer owner() and owners() afterwards
    set(zoltan_.get(), "RETURN_LISTS", "NONE");
    runPartition(zoltan_.get(), nullptr, settings_, " across the processes");
}

template<int Dim>
int ZoltanRegions<Dim>::owner(const Vector<Dim>& x) const
{
    double c[3] = {0, 0, 0};
    for (int d = 0; d < Dim; ++d) c[d] = x[d];
    int proc = 0;
    if (Zoltan_LB_Point_Assign(zoltan_.get(), c, &proc) != ZOLTAN_OK) throw FatalError("Zoltan could not place a point in a subdomain");
    return proc;
}

template<int Dim>
void ZoltanRegions<Dim>::owners(const Vector<Dim>& lower, const Vector<Dim>& upper, std::vector<int>& procs) const
{
    procs.resize(std::size_t(settings_.subdomains));
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (int d = 0; d < Dim; ++d) lo[d] = lower[d], hi[d] = upper[d];
    int n = 0;
    if (Zoltan_LB_Box_Assign(zoltan_.get(), lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], procs.data(), &n) != ZOLTAN_OK)
        throw FatalError("Zoltan could not find the subdomains a box meets");
    procs.resize(std::size_t(n));
}

template class ZoltanRegions<2>;
template class ZoltanRegions<3>;

template<int Dim>
std::vector<int> partitionPoints(const std::vector<Vector<Dim>>& x, const std::vector<double>& w,
                                 const DecompositionSettings& settings)
{
    std::vector<int> part(x.size(), 0);
    if (settings.subdomains == 1 || x.empty()) return part;
    if (x.size() > std::size_t(std::numeric_limits<ZOLTAN_ID_TYPE>::max()))
        throw FatalError(settings.file.string(), 0, std::to_string(x.size()) + " particles are more than Zoltan's ids can count");
    initialiseZoltan();
    Points<Dim> points{x, w};
    auto z = configure(points, settings, MPI_COMM_SELF);
    runPartition(z.get(), &part, settings, "");
    return part;
}

template std::vector<int> partitionPoints<2>(const std::vector<Vector<2>>&, const std::vector<double>&, const DecompositionSettings&);
template std::vector<int> partitionPoints<3>(const std::vector<Vector<3>>&, const std::vector<double>&, const DecompositionSettings&);

}  // namespace sphdem
