#pragma once
// Which ear a temporal-bone segmentation shows, from the handedness of its anatomy in the
// image's LPS frame: the triple product of lateral (EAC minus IAC), anterior (ICA minus the
// sigmoid sinus) and superior (labyrinth minus ICA) directions is positive for a right ear and
// negative for a left one, whatever the rotation. It needs those four structures (by name) and a
// true patient frame: an ADF/PNG stack's axes are taken as L, P, S without knowing them, so its
// answer may be mirrored.
#include "AutosegTypes.h"

namespace fivrs::autoseg {

// Unknown when a structure is missing or the three directions are nearly coplanar.
Side findSide(const Segmentation& segmentation);

}  // namespace fivrs::autoseg
