#include "TissueNameRules.h"

#include <algorithm>
#include <cctype>
#include <initializer_list>

namespace fivrs {

namespace {

using Words = std::vector<std::string>;

bool has(const Words& words, const char* w) { return std::find(words.begin(), words.end(), w) != words.end(); }

bool hasAny(const Words& words, std::initializer_list<const char*> keys) {
  for (const char* k : keys)
    if (has(words, k)) return true;
  return false;
}

// "internal auditory canal", "internal acoustic meatus", "external auditory canal", ... (the
// carotid canal is the artery's, whatever side it is called).
bool namesCanal(const Words& words, const char* side) {
  return has(words, side) && hasAny(words, {"canal", "meatus"}) && !has(words, "carotid");
}

}  // namespace

std::vector<std::string> nameWords(const std::string& name) {
  std::vector<std::string> words;
  std::string w;
  for (char c : name) {
    if (std::isalpha(static_cast<unsigned char>(c))) {
      w += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!w.empty()) {
      words.push_back(w);
      w.clear();
    }
  }
  if (!w.empty()) words.push_back(w);
  return words;
}

std::optional<TissueMaterial> tissueMaterialFromNameRules(const std::string& name) {
  const Words w = nameWords(name);
  if (hasAny(w, {"nerve", "nerves", "nervus", "cn", "chorda", "ganglion", "iac"}) || namesCanal(w, "internal") ||
      (has(w, "spinal") && has(w, "cord")))
    return TissueMaterial::Nerve;
  if (has(w, "sinus") && hasAny(w, {"tympani", "sphenoid", "maxillary", "frontal", "ethmoid", "paranasal"}))
    return TissueMaterial::Air;
  if (hasAny(w, {"ica", "artery", "arteries", "arterial", "carotid", "aorta", "sinus", "sinuses", "dura", "dural",
                 "vein", "veins", "venous", "jugular", "vessel", "vessels", "vascular", "emissary"}))
    return TissueMaterial::Vessel;
  if (hasAny(w, {"air", "eac", "lumen", "cavity", "antrum", "lung", "lungs", "airway", "trachea", "empty"}) ||
      namesCanal(w, "external") || (has(w, "middle") && has(w, "ear")))
    return TissueMaterial::Air;
  if (hasAny(w, {"labyrinth", "labyrinthine", "cochlea", "cochlear", "vestibule", "vestibular", "semicircular", "otic",
                 "aqueduct", "modiolus", "scc", "lscc", "pscc", "sscc"}))
    return TissueMaterial::OticCapsule;
  if (hasAny(w, {"bone", "bones", "bony", "cortical", "trabecular", "cancellous", "malleus", "incus", "stapes",
                 "ossicle", "ossicles", "ossicular", "mastoid", "petrous", "tegmen", "skull", "cranium", "calvaria",
                 "mandible", "maxilla", "vertebra", "vertebrae", "vertebral", "spine", "rib", "ribs", "sternum",
                 "clavicle", "scapula", "pelvis", "femur", "squama", "zygoma", "zygomatic", "styloid", "scutum"}))
    return TissueMaterial::Bone;
  if (hasAny(w, {"soft", "tissue", "tissues", "muscle", "muscles", "skin", "brain", "cerebellum", "membrane", "tmj",
                 "joint", "fat", "tumor", "tumour", "cholesteatoma", "tendon", "ligament", "cartilage", "mucosa",
                 "tensor", "periosteum", "gland", "parotid", "liver", "kidney", "heart", "spleen"}))
    return TissueMaterial::SoftTissue;
  return std::nullopt;
}

bool guardsCriticalStructure(const std::string& name) { return has(nameWords(name), "tegmen"); }

}  // namespace fivrs
