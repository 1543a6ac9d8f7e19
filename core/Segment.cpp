#include "Segment.h"

#include <algorithm>
#include <cctype>

namespace fivrs {

bool isCriticalByDefault(const std::string& segmentName) {
  std::string n = segmentName;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
  // Surgically critical structures of the temporal bone. "canal" alone would match the external
  // auditory canal (drilled on purpose), so only the semicircular canals are matched.
  static const char* kCritical[] = {"nerve",     "chorda",      "artery",   "ica",
                                    "carotid",   "sinus",       "dura",     "tegmen",
                                    "labyrinth", "semicircular", "cochlea", "vestibul",
                                    "vein",      "vessel",      "aqueduct", "iac"};
  for (const char* key : kCritical) {
    const std::string k(key);
    if (k.size() <= 3) {
      // Short abbreviations (ICA, IAC) must be whole words: "ica" is inside "vertical".
      std::size_t pos = 0;
      while ((pos = n.find(k, pos)) != std::string::npos) {
        const bool startOk = pos == 0 || !std::isalpha(static_cast<unsigned char>(n[pos - 1]));
        const std::size_t end = pos + k.size();
        const bool endOk = end == n.size() || !std::isalpha(static_cast<unsigned char>(n[end]));
        if (startOk && endOk) return true;
        pos = end;
      }
    } else if (n.find(k) != std::string::npos) {
      return true;
    }
  }
  return false;
}

}  // namespace fivrs
