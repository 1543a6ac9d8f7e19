#include "FivrsAnatomyTable.h"

#include <cctype>

namespace fivrs {

namespace {
std::string normalized(const std::string& name) {
  std::string n;
  for (char c : name) n += c == ' ' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return n;
}
}  // namespace

const std::vector<FivrsAnatomyEntry>& fivrsAnatomyTable() {
  using M = TissueMaterial;
  // Materials: the EAC and "Empty/air" are the air of the canal and around the head (the canal's
  // bony wall is "Bone"); the IAC segment is the canal's contents, the facial and vestibulocochlear
  // nerves, so it is nerve; the vestibular aqueduct is a channel through the otic capsule; the
  // TMJ is the joint's soft tissue; the sinus and dura are the venous sinus and its lining.
  static const std::vector<FivrsAnatomyEntry> table{
      {"Empty/air", {0, 0, 0, 0}, M::Air},
      {"Bone", {255, 249, 219, 255}, M::Bone},
      {"Sinus_+_Dura", {110, 184, 209, 255}, M::Vessel},
      {"EAC", {255, 225, 214, 255}, M::Air},
      {"TMJ", {100, 0, 0, 255}, M::SoftTissue},
      {"ICA", {216, 100, 79, 255}, M::Vessel},
      {"IAC", {244, 142, 52, 255}, M::Nerve},
      {"Bony_Labyrinth", {91, 123, 91, 255}, M::OticCapsule},
      {"Facial_Nerve", {244, 214, 49, 255}, M::Nerve},
      {"Incus", {0, 255, 149, 255}, M::Bone},
      {"Chorda_Tympani", {151, 131, 29, 255}, M::Nerve},
      {"Malleus", {233, 0, 255, 255}, M::Bone},
      {"Cochlear_Nerve", {219, 244, 52, 255}, M::Nerve},
      {"Vestibular_Aqueduct", {91, 98, 123, 255}, M::OticCapsule},
      {"Stapes", {63, 0, 255, 255}, M::Bone},
      {"Superior_Vestibular_Nerve", {255, 191, 135, 255}, M::Nerve},
      {"Inferior_Vestibular_Nerve", {121, 70, 24, 255}, M::Nerve},
  };
  return table;
}

const FivrsAnatomyEntry* findFivrsAnatomyByName(const std::string& name) {
  const std::string n = normalized(name);
  for (const FivrsAnatomyEntry& e : fivrsAnatomyTable())
    if (normalized(e.name) == n) return &e;
  return nullptr;
}

}  // namespace fivrs
