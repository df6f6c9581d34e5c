// The only minizip translation unit.
#include "fabrication/three_mf.h"

#include <fmt/format.h>
#include <minizip/zip.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "engine/util/atomic_file.h"
#include "engine/util/check.h"

namespace squama::fab {

namespace fs = std::filesystem;

namespace {

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Shortest text that reads back to the same float (what an STL would store).
std::string number(double v) {
  return fmt::format("{}", static_cast<float>(v));
}

std::string model_xml(const std::vector<ThreeMfPart>& parts) {
  std::string x =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<model unit=\"millimeter\" xml:lang=\"en-US\" "
      "xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">\n"
      " <metadata name=\"Application\">squama</metadata>\n"
      " <resources>\n";
  std::vector<Point3> origin(parts.size());
  for (size_t i = 0; i < parts.size(); ++i) {
    const TriMesh& m = parts[i].mesh;
    const Box3 b = bounding_box(m);
    origin[i] = {0.5 * (b.min[0] + b.max[0]), 0.5 * (b.min[1] + b.max[1]), b.min[2]};
    // Rounded to float like the vertices, so vertex + offset is the placed point.
    for (double& c : origin[i]) c = static_cast<float>(c);
    x += fmt::format("  <object id=\"{}\" name=\"{}\" type=\"model\">\n   <mesh>\n    <vertices>\n",
                     i + 1, xml_escaped(parts[i].name));
    for (const Point3& p : m.vertices)
      x += fmt::format("     <vertex x=\"{}\" y=\"{}\" z=\"{}\"/>\n", number(p[0] - origin[i][0]),
                       number(p[1] - origin[i][1]), number(p[2] - origin[i][2]));
    x += "    </vertices>\n    <triangles>\n";
    for (const auto& t : m.triangles)
      x += fmt::format("     <triangle v1=\"{}\" v2=\"{}\" v3=\"{}\"/>\n", t[0], t[1], t[2]);
    x += "    </triangles>\n   </mesh>\n  </object>\n";
  }
  x += " </resources>\n <build>\n";
  for (size_t i = 0; i < parts.size(); ++i)
    x += fmt::format(
        "  <item objectid=\"{}\" transform=\"1 0 0 0 1 0 0 0 1 {} {} {}\" printable=\"{}\"/>\n",
        i + 1, number(origin[i][0]), number(origin[i][1]), number(origin[i][2]),
        parts[i].printable ? 1 : 0);
  return x + " </build>\n</model>\n";
}

const char* const kContentTypes =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\">\n"
    " <Default Extension=\"rels\" "
    "ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/>\n"
    " <Default Extension=\"model\" "
    "ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\"/>\n"
    "</Types>\n";

const char* const kRelationships =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">\n"
    " <Relationship Target=\"/3D/3dmodel.model\" Id=\"rel0\" "
    "Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/>\n"
    "</Relationships>\n";

void add_entry(zipFile zip, const char* name, const std::string& bytes) {
  zip_fileinfo info{};
  info.tmz_date.tm_year = 1980;  // a fixed date: the same parts give the same bytes
  info.tmz_date.tm_mday = 1;
  int rc = zipOpenNewFileInZip64(zip, name, &info, nullptr, 0, nullptr, 0, nullptr, Z_DEFLATED,
                                 Z_DEFAULT_COMPRESSION, bytes.size() >= 0xffffffffu ? 1 : 0);
  SQUAMA_ASSERT(rc == ZIP_OK, std::string("3MF: cannot add ") + name);
  rc = zipWriteInFileInZip(zip, bytes.data(), static_cast<unsigned>(bytes.size()));
  SQUAMA_ASSERT(rc == ZIP_OK, std::string("3MF: cannot write ") + name);
  SQUAMA_ASSERT(zipCloseFileInZip(zip) == ZIP_OK, std::string("3MF: cannot close ") + name);
}

}  // namespace

std::string three_mf_bytes(const std::vector<ThreeMfPart>& parts) {
  // minizip writes to a path: a private temporary file, read back and removed.
  std::string path = (fs::temp_directory_path() / "squama-3mf-XXXXXX").string();
  const int fd = ::mkstemp(path.data());
  SQUAMA_ASSERT(fd >= 0,
                "3MF: cannot create a temporary file in " + fs::temp_directory_path().string());
  ::close(fd);
  zipFile zip = zipOpen64(path.c_str(), APPEND_STATUS_CREATE);
  SQUAMA_ASSERT(zip != nullptr, "3MF: cannot open " + path);
  add_entry(zip, "[Content_Types].xml", kContentTypes);
  add_entry(zip, "_rels/.rels", kRelationships);
  add_entry(zip, "3D/3dmodel.model", model_xml(parts));
  SQUAMA_ASSERT(zipClose(zip, nullptr) == ZIP_OK, "3MF: cannot finish " + path);
  std::string bytes = read_file(path);
  fs::remove(path);
  return bytes;
}

}  // namespace squama::fab
