#pragma once
// One labelled structure of a segmentation, as 3D Slicer's segment table describes it, plus what
// the workstation adds for review and drilling (visibility, opacity, critical flag, tissue
// material and hardness).
#include <array>
#include <optional>
#include <string>

namespace fivrs {

struct Color {
  double r = 1.0, g = 1.0, b = 1.0;  // 0..1
  bool operator==(const Color& o) const { return r == o.r && g == o.g && b == o.b; }
};

// What a structure is made of, as the drill meets it. Each material has a default hardness and
// critical flag; a segment keeps its own copies so the user (or a file) can set them apart.
enum class TissueMaterial { Bone, OticCapsule, SoftTissue, Nerve, Vessel, Air };
inline constexpr TissueMaterial kAllTissueMaterials[] = {TissueMaterial::Bone,   TissueMaterial::OticCapsule,
                                                         TissueMaterial::SoftTissue, TissueMaterial::Nerve,
                                                         TissueMaterial::Vessel, TissueMaterial::Air};

// The lowercase snake_case word written to files and JSON: bone, otic_capsule, soft_tissue,
// nerve, vessel, air.
const char* tissueMaterialKey(TissueMaterial m);
// What a user reads: "Bone", "Otic capsule", ...
const char* tissueMaterialLabel(TissueMaterial m);
// The material for a key (case-insensitive; "otic capsule" and "otic-capsule" too); nullopt when
// the word names no material.
std::optional<TissueMaterial> tissueMaterialFromKey(const std::string& key);
// Removal cost relative to cortical bone (1): the otic capsule is the densest bone of the body,
// soft tissue, nerves and vessels cut easily, air next to nothing (but not nothing: the burr's
// budget divides by it).
double defaultHardness(TissueMaterial m);
// Nerves, vessels (sinus and dura included) and the otic capsule are critical.
bool isCriticalByDefault(TissueMaterial m);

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
  TissueMaterial material = TissueMaterial::Bone;  // consistent with hardness 1, not critical
};

// The material a segment of this name is by default: the FIVRS anatomy colour table's entry of
// that name, else the whole-word name rules (core/TissueNameRules.h).
TissueMaterial defaultTissueMaterial(const std::string& segmentName);
// Critical by default: the default material's flag, plus bony landmarks that guard a critical
// structure (the tegmen, over the dura).
bool isCriticalByDefault(const std::string& segmentName);
// What a reader does once it knows a segment's name: material, hardness and critical flag from
// the defaults. A file's explicit values are applied after this, so they win.
void applyTissueDefaults(Segment& segment);
// Sets the material and the hardness and critical flag that go with it (the Segments panel's
// material column does this: picking "Nerve" makes the structure soft and critical).
void setTissueMaterial(Segment& segment, TissueMaterial material);

}  // namespace fivrs
