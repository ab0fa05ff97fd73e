#include "postprocess/vtk_export.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "core/json.hpp"

namespace crater {

std::string base64(const unsigned char* p, std::size_t n) {
  static const char* tbl = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  std::size_t k = 0;
  for (; k + 2 < n; k += 3) {
    std::uint32_t v = (std::uint32_t(p[k]) << 16) | (std::uint32_t(p[k + 1]) << 8) | p[k + 2];
    out += tbl[(v >> 18) & 63]; out += tbl[(v >> 12) & 63]; out += tbl[(v >> 6) & 63]; out += tbl[v & 63];
  }
  if (k < n) {
    std::uint32_t v = std::uint32_t(p[k]) << 16;
    if (k + 1 < n) v |= std::uint32_t(p[k + 1]) << 8;
    out += tbl[(v >> 18) & 63];
    out += tbl[(v >> 12) & 63];
    out += k + 1 < n ? tbl[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {

// A binary DataArray: UInt64 byte count, then the values, base64 encoded as one block.
template <class T>
std::string data_array(const std::string& name, const char* type, int components, const std::vector<T>& v) {
  std::vector<unsigned char> buf(8 + v.size() * sizeof(T));
  std::uint64_t nbytes = v.size() * sizeof(T);
  std::memcpy(buf.data(), &nbytes, 8);
  if (!v.empty()) std::memcpy(buf.data() + 8, v.data(), nbytes);
  std::ostringstream os;
  // NumberOfTuples: without it VTK reads FieldData arrays (TIME, CYCLE) as empty.
  os << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
     << components << "\" NumberOfTuples=\"" << v.size() / std::size_t(components) << "\" format=\"binary\">"
     << base64(buf.data(), buf.size()) << "</DataArray>\n";
  return os.str();
}

std::string field_label(const std::string& path) {
  std::string s = path;
  for (auto& c : s)
    if (c == '/') c = '.';
  return s;
}

}  // namespace

void write_vti(const std::string& path, const RunState& s, const VtiExtras& extras, bool raw_unknowns) {
  const Grid& g = s.grid();
  const int nx = g.cells[0], ny = g.cells[1];
  std::ostringstream os;
  os.precision(17);
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
     << "  <ImageData WholeExtent=\"0 " << nx << " 0 " << ny << " 0 0\" Origin=\"" << g.lower[0] << " "
     << g.lower[1] << " 0\" Spacing=\"" << g.h(0) << " " << g.h(1) << " " << g.h(0) << "\">\n"
     << "    <FieldData>\n"
     << data_array("TIME", "Float64", 1, std::vector<double>{s.header.time})
     << data_array("CYCLE", "Int64", 1, std::vector<long long>{s.header.cycle});
  for (const auto& e : extras.field) os << data_array(e.name, "Float64", e.components, e.values);
  os << "    </FieldData>\n"
     << "    <Piece Extent=\"0 " << nx << " 0 " << ny << " 0 0\">\n";
  // Node fields (the kinematic velocity) as point data, cell fields as cell data; the
  // ghost layers are left out.
  os << "      <PointData>\n";
  for (const auto& e : s.registry.entries()) {
    if (e.location != Location::node) continue;
    if (e.path.rfind("multimaterial/", 0) == 0) continue;  // the budget log: rows, not a field
    if (e.path.rfind("materials/", 0) == 0 && !raw_unknowns) continue;
    std::vector<double> v;
    v.reserve(std::size_t(nx + 1) * (ny + 1));
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) v.push_back((*e.data)[g.node(i, j)]);
    os << data_array(field_label(e.path), "Float64", 1, v);
  }
  for (const auto& e : extras.point) os << data_array(e.name, "Float64", e.components, e.values);
  os << "      </PointData>\n      <CellData>\n";
  for (const auto& e : s.registry.entries()) {
    if (e.location != Location::cell) continue;
    if (e.path.rfind("materials/", 0) == 0 && !raw_unknowns) continue;
    std::vector<double> v;
    v.reserve(std::size_t(nx) * ny);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) v.push_back((*e.data)[g.cell(i, j)]);
    os << data_array(field_label(e.path), "Float64", 1, v);
  }
  os << "      </CellData>\n    </Piece>\n  </ImageData>\n</VTKFile>\n";
  write_text_atomic(path, os.str());
}

// The fronts as an unstructured grid of line cells (one per marker link): ParaView reads it
// like a polyline, and so does meshio (the Python side reads the fronts through it).
void write_fronts_vtu(const std::string& path, const RunState& s) {
  std::vector<double> pts;
  std::vector<std::int64_t> conn, offsets;
  std::vector<std::uint8_t> types;
  std::vector<std::int32_t> link_front, marker_front;
  std::int64_t base = 0;
  for (std::size_t f = 0; f < s.fronts.size(); ++f) {
    const Front& fr = s.fronts[f];
    const std::size_t n = fr.size();
    for (std::size_t k = 0; k < n; ++k) {
      pts.push_back(fr.x[k]);
      pts.push_back(fr.y[k]);
      pts.push_back(0.0);
      marker_front.push_back(std::int32_t(f));
    }
    if (n >= 2)
      for (std::size_t k = 0; k < fr.link_count(); ++k) {
        conn.push_back(base + std::int64_t(k));
        conn.push_back(base + std::int64_t((k + 1) % n));
        offsets.push_back(std::int64_t(conn.size()));
        types.push_back(3);  // VTK_LINE
        link_front.push_back(std::int32_t(f));
      }
    base += std::int64_t(n);
  }
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
     << "  <UnstructuredGrid>\n"
     << "    <FieldData>\n" << data_array("TIME", "Float64", 1, std::vector<double>{s.header.time}) << "    </FieldData>\n"
     << "    <Piece NumberOfPoints=\"" << base << "\" NumberOfCells=\"" << offsets.size() << "\">\n"
     << "      <Points>\n" << data_array("Points", "Float64", 3, pts) << "      </Points>\n"
     << "      <PointData>\n" << data_array("front", "Int32", 1, marker_front);
  // Per-marker attributes present on every front (others are left out of the file).
  if (!s.fronts.empty())
    for (const auto& attribute : s.fronts[0].attributes) {
      const std::string& name = attribute.first;
      std::vector<double> all;
      bool everywhere = true;
      for (const auto& fr : s.fronts) {
        bool found = false;
        for (const auto& [n2, v2] : fr.attributes)
          if (n2 == name) { all.insert(all.end(), v2.begin(), v2.end()); found = true; }
        everywhere = everywhere && found;
      }
      if (everywhere) os << data_array(name, "Float64", 1, all);
    }
  os << "      </PointData>\n"
     << "      <CellData>\n" << data_array("front", "Int32", 1, link_front) << "      </CellData>\n"
     << "      <Cells>\n" << data_array("connectivity", "Int64", 1, conn) << data_array("offsets", "Int64", 1, offsets)
     << data_array("types", "UInt8", 1, types) << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  write_text_atomic(path, os.str());
}

void write_cracks_vtp(const std::string& path, const RunState& s, const std::vector<CrackFigures>& cracks) {
  std::vector<double> pts, nucleation, length, opening, area;
  std::vector<std::int64_t> conn, offsets;
  std::vector<std::int32_t> id, markers;
  std::int64_t base = 0;
  for (const auto& c : cracks) {
    const Front& f = s.fronts[c.front];
    const std::int64_t n = std::int64_t(f.size());
    for (std::int64_t k = 0; k < n; ++k) {
      pts.insert(pts.end(), {f.x[std::size_t(k)], f.y[std::size_t(k)], 0.0});
      conn.push_back(base + k);
    }
    if (n > 0) conn.push_back(base);  // closed: back to the first marker
    offsets.push_back(std::int64_t(conn.size()));
    base += n;
    id.push_back(c.id);
    markers.push_back(std::int32_t(c.markers));
    nucleation.push_back(c.nucleation_time_s);
    length.push_back(c.length_m);
    opening.push_back(c.opening_m);
    area.push_back(c.area_m2);
  }
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
     << "  <PolyData>\n"
     << "    <FieldData>\n" << data_array("TIME", "Float64", 1, std::vector<double>{s.header.time}) << "    </FieldData>\n"
     << "    <Piece NumberOfPoints=\"" << base << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << offsets.size()
     << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
     << "      <Points>\n" << data_array("Points", "Float64", 3, pts) << "      </Points>\n"
     << "      <CellData>\n" << data_array("crack_id", "Int32", 1, id) << data_array("nucleation_time", "Float64", 1, nucleation)
     << data_array("length", "Float64", 1, length) << data_array("opening", "Float64", 1, opening)
     << data_array("area", "Float64", 1, area) << data_array("markers", "Int32", 1, markers) << "      </CellData>\n"
     << "      <Lines>\n" << data_array("connectivity", "Int64", 1, conn) << data_array("offsets", "Int64", 1, offsets)
     << "      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  write_text_atomic(path, os.str());
}

void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries) {
  std::ostringstream os;
  os.precision(17);
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const auto& e : entries)
    os << "    <DataSet timestep=\"" << e.time << "\" part=\"" << e.part << "\" file=\"" << e.file << "\"/>\n";
  os << "  </Collection>\n</VTKFile>\n";
  write_text_atomic(path, os.str());
}

}  // namespace crater
