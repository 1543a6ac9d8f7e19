#pragma once
// How slice views show intensities and labels; shared by all slice views of a document.
#include "Property.h"

namespace fivrs {

struct WindowLevel {
  double window = 400.0;
  double level = 40.0;
  bool operator==(const WindowLevel& o) const { return window == o.window && level == o.level; }
};

struct SliceDisplaySettings {
  Property<WindowLevel> windowLevel{WindowLevel{3000.0, 600.0}};
  Property<bool> overlayFill{true};
  Property<bool> overlayOutline{true};
  Property<double> overlayOpacity{0.5};  // fill opacity 0..1, times each segment's opacity
};

// Named windows a CT reader expects (HU).
struct WindowPreset {
  const char* name;
  WindowLevel value;
};
inline constexpr WindowPreset kCtWindowPresets[] = {
    {"CT temporal bone", {4000.0, 700.0}},
    {"CT bone", {3000.0, 600.0}},
    {"CT soft tissue", {400.0, 40.0}},
    {"CT brain", {80.0, 40.0}},
};

}  // namespace fivrs
