#include "core/checkpoint.hpp"

#include <hdf5.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <unistd.h>

#include "core/errors.hpp"

namespace crater {

namespace {

// RAII for HDF5 identifiers.
struct Id {
  hid_t id = H5I_INVALID_HID;
  herr_t (*close)(hid_t) = nullptr;
  Id() = default;
  Id(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  Id(Id&& o) noexcept : id(o.id), close(o.close) { o.id = H5I_INVALID_HID; }
  ~Id() {
    if (id >= 0 && close) close(id);
  }
  operator hid_t() const { return id; }
  bool ok() const { return id >= 0; }
};

void quiet_hdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

// The innermost HDF5 error description, for messages ("checksum verification failed").
std::string hdf5_reason() {
  std::string reason;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD,
           [](unsigned n, const H5E_error2_t* e, void* data) -> herr_t {
             auto* r = static_cast<std::string*>(data);
             if (e->desc && *e->desc) *r = e->desc;  // keep the last (innermost) one
             (void)n;
             return 0;
           },
           &reason);
  H5Eclear2(H5E_DEFAULT);
  return reason.empty() ? "HDF5 error" : reason;
}

// ---------- writing ----------

struct Writer {
  std::string path;  // the final name, for messages
  [[noreturn]] void fail(const std::string& what) const {
    throw RunError(path + ": cannot write " + what + ": " + hdf5_reason());
  }
  void check(herr_t s, const std::string& what) const {
    if (s < 0) fail(what);
  }
};

void write_attr_string(const Writer& w, hid_t obj, const char* name, const std::string& value) {
  Id type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  Id attr(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) w.fail(std::string("attribute ") + name);
  const char empty = 0;
  w.check(H5Awrite(attr, type, value.empty() ? &empty : value.data()), std::string("attribute ") + name);
}

template <class T>
void write_attr_array(const Writer& w, hid_t obj, const char* name, hid_t type, const T* v, hsize_t n) {
  Id space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Id attr(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) w.fail(std::string("attribute ") + name);
  w.check(H5Awrite(attr, type, v), std::string("attribute ") + name);
}

void write_attr_i64(const Writer& w, hid_t obj, const char* name, long long v) {
  write_attr_array(w, obj, name, H5T_NATIVE_LLONG, &v, 1);
}
void write_attr_f64(const Writer& w, hid_t obj, const char* name, double v) {
  write_attr_array(w, obj, name, H5T_NATIVE_DOUBLE, &v, 1);
}

// A chunked, Fletcher32-checked dataset of doubles. rank 1 or 2 (dims {ny, nx}).
// growable: the first dimension unlimited (1D fronts and time series may be empty, and a
// series can be extended in place by a reader that appends).
void write_dataset(const Writer& w, hid_t parent, const std::string& name, const double* data,
                   int rank, const hsize_t* dims, bool growable = false) {
  Id dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  hsize_t chunk[2], maxdims[2];
  for (int k = 0; k < rank; ++k) {
    maxdims[k] = rank == 1 || (growable && k == 0) ? H5S_UNLIMITED : dims[k];
    chunk[k] = dims[k] == 0 ? 1 : dims[k];
  }
  // About 64k values a chunk: rows of the grid stacked, markers in runs.
  if (rank == 2) chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(dims[0], 65536 / std::max<hsize_t>(1, dims[1])));
  if (rank == 1) chunk[0] = std::min<hsize_t>(chunk[0], 65536);
  w.check(H5Pset_chunk(dcpl, rank, chunk), "dataset " + name);
  w.check(H5Pset_fletcher32(dcpl), "dataset " + name);
  w.check(H5Pset_obj_track_times(dcpl, false), "dataset " + name);  // bit-identical files
  Id space(H5Screate_simple(rank, dims, maxdims), H5Sclose);
  // Parent groups of a path such as "levelset/disk", created without timestamps.
  std::vector<Id> parents;
  hid_t where = parent;
  std::size_t start = 0;
  for (std::size_t slash; (slash = name.find('/', start)) != std::string::npos; start = slash + 1) {
    std::string g = name.substr(start, slash - start);
    if (H5Lexists(where, g.c_str(), H5P_DEFAULT) > 0) {
      parents.emplace_back(H5Gopen2(where, g.c_str(), H5P_DEFAULT), H5Gclose);
    } else {
      Id gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
      H5Pset_obj_track_times(gcpl, false);
      parents.emplace_back(H5Gcreate2(where, g.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose);
    }
    if (!parents.back().ok()) w.fail("group " + g);
    where = parents.back();
  }
  const std::string leaf = name.substr(start);
  Id ds(H5Dcreate2(where, leaf.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose);
  if (!ds.ok()) w.fail("dataset " + name);
  hsize_t total = 1;
  for (int k = 0; k < rank; ++k) total *= dims[k];
  if (total > 0) w.check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "dataset " + name);
}

Id create_group(const Writer& w, hid_t parent, const std::string& name) {
  Id gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  H5Pset_obj_track_times(gcpl, false);
  Id g(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose);
  if (!g.ok()) w.fail("group " + name);
  return g;
}

void fsync_path(const std::string& p, bool directory) {
  int fd = ::open(p.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// ---------- reading ----------

struct Reader {
  std::string path;
  [[noreturn]] void fail(const std::string& what, const std::string& why) const {
    throw InputError(path + ": " + what + ": " + why);
  }
  [[noreturn]] void fail_hdf5(const std::string& what) const { fail(what, hdf5_reason()); }
};

bool attr_exists(hid_t obj, const char* name) { return H5Aexists(obj, name) > 0; }

std::string read_attr_string(const Reader& r, hid_t obj, const char* name) {
  if (!attr_exists(obj, name)) r.fail(std::string("attribute ") + name, "missing");
  Id attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) r.fail_hdf5(std::string("attribute ") + name);
  Id type(H5Aget_type(attr), H5Tclose);
  if (H5Tget_class(type) != H5T_STRING) r.fail(std::string("attribute ") + name, "not a string");
  std::size_t n = H5Tget_size(type);
  std::string s(n, '\0');
  Id mem(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mem, n);
  H5Tset_strpad(mem, H5T_STR_NULLPAD);
  if (H5Aread(attr, mem, s.data()) < 0) r.fail_hdf5(std::string("attribute ") + name);
  s.resize(std::strlen(s.c_str()));
  return s;
}

template <class T>
std::vector<T> read_attr_array(const Reader& r, hid_t obj, const char* name, hid_t memtype) {
  if (!attr_exists(obj, name)) r.fail(std::string("attribute ") + name, "missing");
  Id attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) r.fail_hdf5(std::string("attribute ") + name);
  Id space(H5Aget_space(attr), H5Sclose);
  hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 1 || n > 16) r.fail(std::string("attribute ") + name, "unexpected size");
  std::vector<T> v(static_cast<std::size_t>(n));
  if (H5Aread(attr, memtype, v.data()) < 0) r.fail_hdf5(std::string("attribute ") + name);
  return v;
}

long long read_attr_i64(const Reader& r, hid_t obj, const char* name) {
  return read_attr_array<long long>(r, obj, name, H5T_NATIVE_LLONG)[0];
}
double read_attr_f64(const Reader& r, hid_t obj, const char* name) {
  return read_attr_array<double>(r, obj, name, H5T_NATIVE_DOUBLE)[0];
}

// Reads a dataset of doubles, checking its shape; the Fletcher32 filter verifies the data.
std::vector<double> read_dataset(const Reader& r, hid_t parent, const std::string& group,
                                 const std::string& leaf, int rank,
                                 const hsize_t* expect /* nullptr: any 1D */) {
  const std::string name = group + "/" + leaf;  // the full path, for messages
  if (H5Lexists(parent, leaf.c_str(), H5P_DEFAULT) <= 0) r.fail("dataset " + name, "missing");
  Id ds(H5Dopen2(parent, leaf.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds.ok()) r.fail_hdf5("dataset " + name);
  Id space(H5Dget_space(ds), H5Sclose);
  if (H5Sget_simple_extent_ndims(space) != rank) r.fail("dataset " + name, "wrong rank");
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  if (expect)
    for (int k = 0; k < rank; ++k)
      if (dims[k] != expect[k])
        r.fail("dataset " + name, "shape does not match the grid (" + std::to_string(dims[k]) +
                                      " != " + std::to_string(expect[k]) + ")");
  Id dcpl(H5Dget_create_plist(ds), H5Pclose);
  bool checksummed = false;
  int nf = H5Pget_nfilters(dcpl);
  for (int k = 0; k < nf; ++k) {
    unsigned flags = 0;
    size_t nelem = 0;
    unsigned cd[4];
    char fname[64];
    unsigned fc = 0;
    if (H5Pget_filter2(dcpl, unsigned(k), &flags, &nelem, cd, sizeof fname, fname, &fc) == H5Z_FILTER_FLETCHER32)
      checksummed = true;
  }
  if (!checksummed) r.fail("dataset " + name, "written without the Fletcher32 checksum");
  hsize_t total = 1;
  for (int k = 0; k < rank; ++k) total *= dims[k];
  std::vector<double> v(total);
  if (total > 0 && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
    std::string why = hdf5_reason();
    r.fail("dataset " + name, "unreadable, data corrupted (" + why + ")");
  }
  return v;
}

// Reads /series/<path>: the column names (attribute "columns", comma-separated) and the
// rows x columns values, checking the shape against the names.
void read_series(const Reader& r, hid_t f, const std::string& path, std::vector<std::string>& columns,
                 std::vector<double>& rows) {
  const std::string where = "/series/" + path;
  if (H5Lexists(f, "series", H5P_DEFAULT) <= 0) r.fail("group /series", "missing");
  Id sg(H5Gopen2(f, "series", H5P_DEFAULT), H5Gclose);
  if (!sg.ok()) r.fail_hdf5("group /series");
  if (H5Lexists(sg, path.c_str(), H5P_DEFAULT) <= 0) r.fail("dataset " + where, "missing");
  hsize_t dims[2] = {0, 0};
  {
    Id ds(H5Dopen2(sg, path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!ds.ok()) r.fail_hdf5("dataset " + where);
    const std::string names = read_attr_string(r, ds, "columns");
    columns.clear();
    for (std::size_t start = 0;;) {
      const std::size_t comma = names.find(',', start);
      columns.push_back(names.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    Id space(H5Dget_space(ds), H5Sclose);
    if (H5Sget_simple_extent_ndims(space) != 2) r.fail("dataset " + where, "wrong rank");
    H5Sget_simple_extent_dims(space, dims, nullptr);
  }
  const hsize_t expect[2] = {dims[0], hsize_t(columns.size())};
  rows = read_dataset(r, sg, "/series", path, 2, expect);
}

Id open_file(const Reader& r) {
  quiet_hdf5();
  std::error_code ec;
  if (!std::filesystem::exists(r.path, ec)) throw InputError(r.path + ": no such checkpoint");
  htri_t is = H5Fis_hdf5(r.path.c_str());
  if (is <= 0) throw InputError(r.path + ": not an HDF5 checkpoint (truncated or not HDF5)");
  Id f(H5Fopen(r.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!f.ok()) throw InputError(r.path + ": cannot open checkpoint (truncated or corrupted: " + hdf5_reason() + ")");
  return f;
}

void check_format(const Reader& r, hid_t f) {
  std::string fmt = read_attr_string(r, f, "format");
  if (fmt != kCheckpointFormat) r.fail("attribute format", "'" + fmt + "' is not a crater checkpoint");
  long long v = read_attr_i64(r, f, "schema_version");
  if (v != kCheckpointSchema)
    r.fail("attribute schema_version", "schema version " + std::to_string(v) +
                                           " is not supported (this crater reads version " +
                                           std::to_string(kCheckpointSchema) +
                                           (v < kCheckpointSchema ? "; written by an older crater: run crater-pre on its scene again)" : ")"));
}

}  // namespace

void write_checkpoint(const std::string& path, const CheckpointHeader& h, const Grid& g,
                      const FieldRegistry& fields, const std::vector<Front>& fronts) {
  namespace fs = std::filesystem;
  quiet_hdf5();
  Writer w{path};
  fs::path final_path(path);
  fs::path dir = final_path.has_parent_path() ? final_path.parent_path() : fs::path(".");
  fs::create_directories(dir);
  const std::string tmp = (dir / ("." + final_path.filename().string() + ".tmp" + std::to_string(::getpid()))).string();
  {
    Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    // v1.8+ object headers carry checksums of their own, so corrupted metadata is caught.
    H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
    Id fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
    H5Pset_obj_track_times(fcpl, false);  // the root group, too: bit-identical files
    Id f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, fcpl, fapl), H5Fclose);
    if (!f.ok()) w.fail("file (temporary " + tmp + ")");
    // 1. Root attributes.
    write_attr_string(w, f, "format", kCheckpointFormat);
    write_attr_i64(w, f, "schema_version", kCheckpointSchema);
    write_attr_i64(w, f, "cycle", h.cycle);
    write_attr_f64(w, f, "time", h.time);
    write_attr_f64(w, f, "dt", h.dt);
    write_attr_i64(w, f, "output_index", h.output_index);
    write_attr_f64(w, f, "next_output_time", h.next_output_time);
    write_attr_string(w, f, "scene", h.scene_text);
    write_attr_string(w, f, "scene_path", h.scene_path);
    write_attr_string(w, f, "producer", h.producer);
    // 2. /grid
    {
      Id grp = create_group(w, f, "grid");
      write_attr_string(w, grp, "geometry", to_string(g.geometry));
      long long cells[2] = {g.cells[0], g.cells[1]};
      write_attr_array(w, grp, "cells", H5T_NATIVE_LLONG, cells, 2);
      write_attr_array(w, grp, "lower", H5T_NATIVE_DOUBLE, g.lower.data(), 2);
      write_attr_array(w, grp, "upper", H5T_NATIVE_DOUBLE, g.upper.data(), 2);
      double spacing[2] = {g.h(0), g.h(1)};
      write_attr_array(w, grp, "spacing", H5T_NATIVE_DOUBLE, spacing, 2);
      write_attr_i64(w, grp, "ghost", g.ghost);
    }
    // 3. /fields/<path>, each with its location.
    {
      Id grp = create_group(w, f, "fields");
      for (const auto& e : fields.entries()) {
        hsize_t dims[2];
        if (e.location == Location::cell) {
          dims[0] = hsize_t(g.cell_ny());
          dims[1] = hsize_t(g.cell_nx());
        } else {
          dims[0] = hsize_t(g.node_ny());
          dims[1] = hsize_t(g.node_nx());
        }
        write_dataset(w, grp, e.path, e.data->data(), 2, dims);
        Id ds(H5Dopen2(grp, e.path.c_str(), H5P_DEFAULT), H5Dclose);
        write_attr_string(w, ds, "location", to_string(e.location));
      }
    }
    // 4. /series/<path>: rows x columns, the column names as an attribute.
    {
      Id grp = create_group(w, f, "series");
      for (const auto& e : fields.series()) {
        const std::size_t nc = e.columns->size();
        if (e.rows->size() % nc != 0) throw RunError(path + ": series " + e.path + " has a partial row");
        hsize_t dims[2] = {hsize_t(e.rows->size() / nc), hsize_t(nc)};
        write_dataset(w, grp, e.path, e.rows->data(), 2, dims, true);
        std::string names;
        for (std::size_t c = 0; c < nc; ++c) names += (c ? "," : "") + (*e.columns)[c];
        Id ds(H5Dopen2(grp, e.path.c_str(), H5P_DEFAULT), H5Dclose);
        write_attr_string(w, ds, "columns", names);
      }
    }
    // 5. /fronts/<name>: coordinates in link order, flags, per-marker attributes.
    {
      Id grp = create_group(w, f, "fronts");
      for (const auto& fr : fronts) {
        Id fg = create_group(w, grp, fr.name);
        write_attr_string(w, fg, "body", fr.body);
        write_attr_i64(w, fg, "closed", fr.closed ? 1 : 0);
        write_attr_i64(w, fg, "ends_on_axis", fr.ends_on_axis ? 1 : 0);
        write_attr_i64(w, fg, "crack", fr.crack ? 1 : 0);
        hsize_t n = fr.x.size();
        write_dataset(w, fg, "x", fr.x.data(), 1, &n);
        write_dataset(w, fg, "y", fr.y.data(), 1, &n);
        Id ag = create_group(w, fg, "attributes");
        for (const auto& [name, values] : fr.attributes) {
          if (values.size() != n) throw RunError(path + ": front " + fr.name + " attribute " + name + " has the wrong length");
          write_dataset(w, ag, name, values.data(), 1, &n);
        }
      }
    }
    w.check(H5Fflush(f, H5F_SCOPE_GLOBAL), "file (flush)");
  }
  fsync_path(tmp, false);
  std::error_code ec;
  fs::rename(tmp, final_path, ec);
  if (ec) throw RunError(path + ": cannot rename the temporary checkpoint into place: " + ec.message());
  fsync_path(dir.string(), true);
}

CheckpointHeader read_checkpoint_header(const std::string& path, Grid* grid) {
  Reader r{path};
  Id f = open_file(r);
  check_format(r, f);
  CheckpointHeader h;
  h.cycle = read_attr_i64(r, f, "cycle");
  h.time = read_attr_f64(r, f, "time");
  h.dt = read_attr_f64(r, f, "dt");
  h.output_index = read_attr_i64(r, f, "output_index");
  h.next_output_time = read_attr_f64(r, f, "next_output_time");
  h.scene_text = read_attr_string(r, f, "scene");
  h.scene_path = read_attr_string(r, f, "scene_path");
  h.producer = read_attr_string(r, f, "producer");
  if (grid) {
    if (H5Lexists(f, "grid", H5P_DEFAULT) <= 0) r.fail("group /grid", "missing");
    Id grp(H5Gopen2(f, "grid", H5P_DEFAULT), H5Gclose);
    if (!grp.ok()) r.fail_hdf5("group /grid");
    std::string geo = read_attr_string(r, grp, "geometry");
    if (geo == "planar") grid->geometry = Geometry::planar;
    else if (geo == "axisymmetric") grid->geometry = Geometry::axisymmetric;
    else r.fail("/grid attribute geometry", "unknown geometry '" + geo + "'");
    auto cells = read_attr_array<long long>(r, grp, "cells", H5T_NATIVE_LLONG);
    auto lower = read_attr_array<double>(r, grp, "lower", H5T_NATIVE_DOUBLE);
    auto upper = read_attr_array<double>(r, grp, "upper", H5T_NATIVE_DOUBLE);
    if (cells.size() != 2 || lower.size() != 2 || upper.size() != 2) r.fail("/grid", "wrong attribute sizes");
    for (int a = 0; a < 2; ++a) {
      if (cells[a] <= 0 || cells[a] > (1 << 16)) r.fail("/grid attribute cells", "non-physical cell count");
      grid->cells[a] = int(cells[a]);
      grid->lower[a] = lower[a];
      grid->upper[a] = upper[a];
    }
    grid->ghost = int(read_attr_i64(r, grp, "ghost"));
    if (grid->ghost < 1 || grid->ghost > 8) r.fail("/grid attribute ghost", "out of range");
  }
  return h;
}

void read_checkpoint_data(const std::string& path, const FieldRegistry& fields,
                          std::vector<Front>& fronts) {
  Reader r{path};
  Id f = open_file(r);
  check_format(r, f);
  Grid g;
  read_checkpoint_header(path, &g);
  if (H5Lexists(f, "fields", H5P_DEFAULT) <= 0) r.fail("group /fields", "missing");
  Id grp(H5Gopen2(f, "fields", H5P_DEFAULT), H5Gclose);
  if (!grp.ok()) r.fail_hdf5("group /fields");
  for (const auto& e : fields.entries()) {
    hsize_t dims[2];
    dims[0] = hsize_t(e.location == Location::cell ? g.cell_ny() : g.node_ny());
    dims[1] = hsize_t(e.location == Location::cell ? g.cell_nx() : g.node_nx());
    if (e.data->size() != dims[0] * dims[1])
      throw RunError(path + ": field " + e.path + " is sized for another grid");
    *e.data = read_dataset(r, grp, "/fields", e.path, 2, dims);
  }
  for (const auto& e : fields.series()) {
    std::vector<std::string> names;
    read_series(r, f, e.path, names, *e.rows);
    if (names != *e.columns) {
      std::string got, expect;
      for (const auto& n : names) got += (got.empty() ? "" : ",") + n;
      for (const auto& n : *e.columns) expect += (expect.empty() ? "" : ",") + n;
      r.fail("dataset /series/" + e.path, "columns '" + got + "' do not match the scene's '" + expect + "'");
    }
  }
  fronts.clear();
  if (H5Lexists(f, "fronts", H5P_DEFAULT) <= 0) r.fail("group /fronts", "missing");
  Id fg(H5Gopen2(f, "fronts", H5P_DEFAULT), H5Gclose);
  if (!fg.ok()) r.fail_hdf5("group /fronts");
  H5G_info_t info;
  if (H5Gget_info(fg, &info) < 0) r.fail_hdf5("group /fronts");
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char name[256];
    if (H5Lget_name_by_idx(fg, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT) < 0)
      r.fail_hdf5("group /fronts");
    Front fr;
    fr.name = name;
    Id one(H5Gopen2(fg, name, H5P_DEFAULT), H5Gclose);
    if (!one.ok()) r.fail_hdf5(std::string("front ") + name);
    Reader rf{path};
    fr.body = read_attr_string(rf, one, "body");
    fr.closed = read_attr_i64(rf, one, "closed") != 0;
    fr.ends_on_axis = read_attr_i64(rf, one, "ends_on_axis") != 0;
    // (Checkpoints written before cracks existed have no such attribute: no cracks.)
    fr.crack = H5Aexists(one, "crack") > 0 && read_attr_i64(rf, one, "crack") != 0;
    const std::string where = std::string("/fronts/") + name;
    fr.x = read_dataset(r, one, where, "x", 1, nullptr);
    fr.y = read_dataset(r, one, where, "y", 1, nullptr);
    if (fr.x.size() != fr.y.size()) r.fail(std::string("front ") + name, "x and y differ in length");
    if (H5Lexists(one, "attributes", H5P_DEFAULT) > 0) {
      Id ag(H5Gopen2(one, "attributes", H5P_DEFAULT), H5Gclose);
      H5G_info_t ai;
      if (!ag.ok() || H5Gget_info(ag, &ai) < 0) r.fail_hdf5(std::string("front ") + name + " attributes");
      for (hsize_t a = 0; a < ai.nlinks; ++a) {
        char an[256];
        H5Lget_name_by_idx(ag, ".", H5_INDEX_NAME, H5_ITER_INC, a, an, sizeof an, H5P_DEFAULT);
        auto v = read_dataset(r, ag, where + "/attributes", an, 1, nullptr);
        if (v.size() != fr.x.size()) r.fail(std::string("front ") + name + " attribute " + an, "wrong length");
        fr.attributes.emplace_back(an, std::move(v));
      }
    }
    fronts.push_back(std::move(fr));
  }
}

void read_checkpoint_series(const std::string& path, const std::string& series, std::vector<std::string>& columns,
                            std::vector<double>& rows) {
  Reader r{path};
  Id f = open_file(r);
  check_format(r, f);
  read_series(r, f, series, columns, rows);
}

std::vector<std::string> checkpoint_field_paths(const std::string& path) {
  Reader r{path};
  Id f = open_file(r);
  check_format(r, f);
  std::vector<std::string> out;
  if (H5Lexists(f, "fields", H5P_DEFAULT) <= 0) return out;
  struct Ctx { std::vector<std::string>* out; };
  Ctx ctx{&out};
  H5Ovisit(f, H5_INDEX_NAME, H5_ITER_INC,
           [](hid_t, const char* name, const H5O_info_t* info, void* data) -> herr_t {
             if (info->type == H5O_TYPE_DATASET) {
               std::string n(name);
               if (n.rfind("fields/", 0) == 0) static_cast<Ctx*>(data)->out->push_back(n.substr(7));
             }
             return 0;
           },
           &ctx);
  return out;
}

}  // namespace crater
