#include "runner/xdmf_writer.h"

#include <cstdio>
#include <fstream>

namespace wake {
namespace {

void dataItem(std::ostream& out, const std::string& h5, const std::string& dataset,
              std::size_t rows, int cols) {
  out << "<DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"" << rows;
  if (cols > 1) out << " " << cols;
  out << "\">" << h5 << ":" << dataset << "</DataItem>";
}

void attribute(std::ostream& out, const std::string& name, bool vector, const std::string& h5,
               const std::string& dataset, std::size_t rows) {
  out << "      <Attribute Name=\"" << name << "\" AttributeType=\""
      << (vector ? "Vector" : "Scalar") << "\" Center=\"Node\">";
  dataItem(out, h5, dataset, rows, vector ? 3 : 1);
  out << "</Attribute>\n";
}

void polyvertexGrid(std::ostream& out, const std::string& name, const std::string& h5,
                    const std::string& positions, std::size_t count) {
  out << "    <Grid Name=\"" << name << "\" GridType=\"Uniform\">\n"
      << "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << count << "\"/>\n"
      << "      <Geometry GeometryType=\"XYZ\">";
  dataItem(out, h5, positions, count, 3);
  out << "</Geometry>\n";
}

}  // namespace

XdmfWriter::XdmfWriter(std::string xmf_path, const std::string& h5_path, std::size_t boundary_count,
                       bool moving_boundary, std::vector<XdmfAttribute> liquid_attributes)
    : xmf_path_(std::move(xmf_path)),
      boundary_count_(boundary_count),
      moving_boundary_(moving_boundary),
      liquid_attributes_(std::move(liquid_attributes)) {
  const auto slash = h5_path.rfind('/');
  h5_name_ = slash == std::string::npos ? h5_path : h5_path.substr(slash + 1);
}

void XdmfWriter::addFrame(const std::string& group_name, double time, std::size_t liquid_count,
                          bool rewrite) {
  frames_.push_back({group_name, time, liquid_count});
  if (rewrite) write();
}

void XdmfWriter::write() const {
  // Write beside and rename, so a reader never sees half a file.
  const std::string tmp = xmf_path_ + ".tmp";
  {
    std::ofstream out(tmp);
    out.precision(17);
    out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
    out << "  <Grid Name=\"liquid\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const Frame& f : frames_) {
      const std::string base = "/frames/" + f.group + "/";
      polyvertexGrid(out, "liquid_" + f.group, h5_name_, base + "positions", f.count);
      out << "      <Time Value=\"" << f.time << "\"/>\n";
      for (const XdmfAttribute& a : liquid_attributes_)
        attribute(out, a.name, a.vector, h5_name_, base + a.dataset, f.count);
      out << "    </Grid>\n";
    }
    out << "  </Grid>\n";
    if (boundary_count_ > 0 && moving_boundary_) {
      out << "  <Grid Name=\"boundary\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
      for (const Frame& f : frames_) {
        const std::string base = "/frames/" + f.group + "/";
        polyvertexGrid(out, "boundary_" + f.group, h5_name_, base + "boundary_positions",
                       boundary_count_);
        out << "      <Time Value=\"" << f.time << "\"/>\n";
        attribute(out, "velocity", true, h5_name_, base + "boundary_velocities", boundary_count_);
        out << "    </Grid>\n";
      }
      out << "  </Grid>\n";
    } else if (boundary_count_ > 0) {
      polyvertexGrid(out, "boundary", h5_name_, "/boundary/positions", boundary_count_);
      attribute(out, "normal", true, h5_name_, "/boundary/normals", boundary_count_);
      attribute(out, "volume", false, h5_name_, "/boundary/volume", boundary_count_);
      out << "    </Grid>\n";
    }
    out << "  </Domain>\n</Xdmf>\n";
  }
  std::rename(tmp.c_str(), xmf_path_.c_str());
}

}  // namespace wake
