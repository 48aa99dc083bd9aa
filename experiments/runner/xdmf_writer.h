// XDMF 3 sidecar for the HDF5 output, so ParaView (Xdmf3 reader) opens the particles directly:
// a temporal collection of polyvertex grids (liquid, fields per frame) plus the static boundary.
// The whole file is rewritten after every frame, so it is valid whenever the run stops.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace wake {

// A per-particle field of every liquid frame that ParaView shows: its name there and the
// frame's dataset (float64, (N,) or (N, 3)).
struct XdmfAttribute {
  std::string name;
  std::string dataset;
  bool vector = false;
};

class XdmfWriter {
 public:
  // xmf_path: the sidecar to write; h5_path: the HDF5 file it refers to (by file name, so the
  // two can be moved together). liquid_attributes: the frames' fields besides the positions,
  // from the liquid's declarations (the HDF5 writer lists them).
  // moving_boundary: boundary positions are per frame (a second temporal collection).
  XdmfWriter(std::string xmf_path, const std::string& h5_path, std::size_t boundary_count,
             bool moving_boundary, std::vector<XdmfAttribute> liquid_attributes);

  // rewrite = false defers writing the sidecar to the next addFrame (used when a resumed run
  // re-lists the frames already in its file).
  void addFrame(const std::string& group_name, double time, std::size_t liquid_count,
                bool rewrite = true);
  // Rewrites the sidecar from the frames listed so far.
  void write() const;

 private:
  struct Frame {
    std::string group;
    double time;
    std::size_t count;
  };

  std::string xmf_path_;
  std::string h5_name_;
  std::size_t boundary_count_;
  bool moving_boundary_;
  std::vector<XdmfAttribute> liquid_attributes_;
  std::vector<Frame> frames_;
};

}  // namespace wake
