#include "Segment.h"

#include <algorithm>
#include <cctype>

#include "FivrsAnatomyTable.h"
#include "TissueNameRules.h"

namespace fivrs {

namespace {
struct MaterialInfo {
  TissueMaterial material;
  const char* key;
  const char* label;
  double hardness;
  bool critical;
};
// Hardness: cortical bone is the unit; the otic capsule (1.4) and the soft classes (0.35) are the
// values the simulation used before materials were explicit, so drilling feels as it did.
constexpr MaterialInfo kMaterials[] = {
    {TissueMaterial::Bone, "bone", "Bone", 1.0, false},
    {TissueMaterial::OticCapsule, "otic_capsule", "Otic capsule", 1.4, true},
    {TissueMaterial::SoftTissue, "soft_tissue", "Soft tissue", 0.35, false},
    {TissueMaterial::Nerve, "nerve", "Nerve", 0.35, true},
    {TissueMaterial::Vessel, "vessel", "Vessel", 0.35, true},
    {TissueMaterial::Air, "air", "Air", 0.05, false},
};

const MaterialInfo& infoOf(TissueMaterial m) {
  for (const MaterialInfo& i : kMaterials)
    if (i.material == m) return i;
  return kMaterials[0];
}
}  // namespace

const char* tissueMaterialKey(TissueMaterial m) { return infoOf(m).key; }
const char* tissueMaterialLabel(TissueMaterial m) { return infoOf(m).label; }
double defaultHardness(TissueMaterial m) { return infoOf(m).hardness; }
bool isCriticalByDefault(TissueMaterial m) { return infoOf(m).critical; }

std::optional<TissueMaterial> tissueMaterialFromKey(const std::string& key) {
  std::string k;
  for (char c : key) {
    if (std::isspace(static_cast<unsigned char>(c)) && k.empty()) continue;  // leading blanks
    k += c == ' ' || c == '-' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  while (!k.empty() && (k.back() == '_' || std::isspace(static_cast<unsigned char>(k.back())))) k.pop_back();
  for (const MaterialInfo& i : kMaterials)
    if (k == i.key) return i.material;
  return std::nullopt;
}

TissueMaterial defaultTissueMaterial(const std::string& segmentName) {
  if (const FivrsAnatomyEntry* e = findFivrsAnatomyByName(segmentName)) return e->material;
  // A name no rule knows is most likely bone: what a temporal-bone CT threshold gives.
  return tissueMaterialFromNameRules(segmentName).value_or(TissueMaterial::Bone);
}

bool isCriticalByDefault(const std::string& segmentName) {
  return isCriticalByDefault(defaultTissueMaterial(segmentName)) || guardsCriticalStructure(segmentName);
}

void applyTissueDefaults(Segment& segment) {
  segment.material = defaultTissueMaterial(segment.name);
  segment.hardness = defaultHardness(segment.material);
  segment.critical = isCriticalByDefault(segment.material) || guardsCriticalStructure(segment.name);
}

void setTissueMaterial(Segment& segment, TissueMaterial material) {
  segment.material = material;
  segment.hardness = defaultHardness(material);
  segment.critical = isCriticalByDefault(material) || guardsCriticalStructure(segment.name);
}

}  // namespace fivrs
