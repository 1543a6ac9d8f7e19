#pragma once
// One labelled structure of a segmentation, as 3D Slicer's segment table describes it, plus what
// the workstation adds for review and drilling (visibility, opacity, critical flag, hardness).
#include <array>
#include <string>

namespace fivrs {

struct Color {
  double r = 1.0, g = 1.0, b = 1.0;  // 0..1
  bool operator==(const Color& o) const { return r == o.r && g == o.g && b == o.b; }
};

struct Segment {
  std::string id;    // stable identifier (Slicer's SegmentN_ID)
  std::string name;  // what the user reads
  int labelValue = 1;
  int layer = 0;
  Color color;
  bool critical = false;  // warn when the burr comes near
  bool visible2D = true;
  bool visible3D = true;
  double opacity = 1.0;   // 0..1, used by slice overlay and 3D view
  double hardness = 1.0;  // relative removal resistance for drilling (bone = 1)
};

// Nerves, vessels, sinus/dura and the labyrinth are critical unless the user says otherwise.
bool isCriticalByDefault(const std::string& segmentName);

}  // namespace fivrs
