#include "SegNrrdStorage.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <mutex>
#include <set>

namespace fivrs {

namespace {

struct RegistryEntry {
  std::weak_ptr<const Segmentation> owner;
  SegNrrdMetadata metadata;
};
std::mutex gRegistryMutex;
std::map<const Segmentation*, RegistryEntry> gRegistry;

// Colours for segments a file gives none (Slicer's generic anatomy colours, first ones).
const Color kPalette[] = {{0.5, 0.68, 0.5},   {0.94, 0.84, 0.57}, {0.69, 0.48, 0.4},  {0.43, 0.72, 0.82},
                          {0.86, 0.59, 0.59}, {0.56, 0.55, 0.72}, {0.78, 0.78, 0.92}, {0.99, 0.91, 0.62}};

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// The workstation's own SegmentN_ fields: the tissue a segment is made of, as the drill meets it.
// Slicer reads past fields it does not know; a file without them gets the name's defaults.
const char* const kMaterialKey = "FivrsMaterial";
const char* const kHardnessKey = "FivrsHardness";
const char* const kCriticalKey = "FivrsCritical";

// Explicit values of the file over the name's defaults; a value that cannot be read is reported
// and the default kept.
void applyMaterialFields(Segment& s, std::map<std::string, std::string>& f, std::vector<Warning>* warnings) {
  applyTissueDefaults(s);
  auto bad = [&](const char* key, const std::string& value, const std::string& expected) {
    warnings->push_back({"invalid-segment", "segment '" + s.name + "': " + key + " '" + value + "' is not " + expected +
                                                "; the default for its name is used"});
  };
  if (f.count(kMaterialKey)) {
    if (const auto m = tissueMaterialFromKey(f[kMaterialKey])) setTissueMaterial(s, *m);
    else bad(kMaterialKey, f[kMaterialKey], "bone, otic_capsule, soft_tissue, nerve, vessel or air");
  }
  if (f.count(kHardnessKey)) {
    double h = 0;
    if (parseDouble(f[kHardnessKey], &h) && h > 0 && std::isfinite(h)) s.hardness = h;
    else bad(kHardnessKey, f[kHardnessKey], "a positive number");
  }
  if (f.count(kCriticalKey)) {
    if (f[kCriticalKey] == "1" || f[kCriticalKey] == "0") s.critical = f[kCriticalKey] == "1";
    else bad(kCriticalKey, f[kCriticalKey], "0 or 1");
  }
}

// "Segment12_Name" -> index 12, suffix "Name"; false for anything else ("Segmentation_...").
bool splitSegmentKey(const std::string& key, int* index, std::string* suffix) {
  if (!startsWith(key, "Segment") || key.size() < 9 || !std::isdigit(static_cast<unsigned char>(key[7]))) return false;
  const std::size_t underscore = key.find('_', 7);
  if (underscore == std::string::npos) return false;
  std::int64_t n = 0;
  if (!parseInt64(key.substr(7, underscore - 7), &n) || n < 0 || n > 1000000) return false;
  *index = static_cast<int>(n);
  *suffix = key.substr(underscore + 1);
  return true;
}

Color parseColor(const std::string& text, const Color& fallback) {
  const auto words = splitWords(text);
  double c[3];
  if (words.size() < 3) return fallback;
  for (int i = 0; i < 3; ++i)
    if (!parseDouble(words[i], &c[i])) return fallback;
  return {std::clamp(c[0], 0.0, 1.0), std::clamp(c[1], 0.0, 1.0), std::clamp(c[2], 0.0, 1.0)};
}

// Whether a voxel value is a label an 8-bit layer can hold (whole number 0..255).
template <typename T> bool isLabel(T v) {
  if constexpr (std::is_floating_point_v<T>) return v >= 0 && v <= 255 && v == std::floor(v);
  else if constexpr (sizeof(T) == 1 && std::is_unsigned_v<T>) return true;
  else if constexpr (std::is_unsigned_v<T>) return v <= 255;
  else return v >= 0 && v <= 255;
}

template <typename T> bool scatter(const std::uint8_t* data, std::size_t count, std::vector<std::uint8_t*>& layers,
                                   std::uint64_t inner, std::uint64_t& i, std::uint64_t& l, std::uint64_t& o,
                                   bool binarize, std::string* why) {
  const std::uint64_t layerCount = layers.size();
  for (std::size_t e = 0; e < count; ++e) {
    T v;
    std::memcpy(&v, data + e * sizeof(T), sizeof(T));
    if (!isLabel(v)) {
      *why = "label value " + formatGeneral(static_cast<double>(v), 10) + " cannot be stored in an 8-bit label layer; "
             "3D Slicer segmentations use 0..255";
      return false;
    }
    const auto label = static_cast<std::uint8_t>(v);
    layers[l][o * inner + i] = binarize && label ? 1 : label;
    if (++i == inner) {
      i = 0;
      if (++l == layerCount) {
        l = 0;
        ++o;
      }
    }
  }
  return true;
}

class LayerScatterSink : public PayloadSink {
 public:
  LayerScatterSink(std::vector<std::uint8_t*> layers, std::uint64_t inner, ScalarType type, bool binarize)
      : layers_(std::move(layers)), inner_(inner), type_(type), binarize_(binarize) {}
  bool write(const std::uint8_t* data, std::size_t size) override {
    const std::size_t n = size / scalarSize(type_);
    if (type_ == ScalarType::UInt8 && !binarize_ && inner_ == 1) return writeInterleavedBytes(data, n);
    switch (type_) {
      case ScalarType::UInt8: return scatter<std::uint8_t>(data, n, layers_, inner_, i_, l_, o_, binarize_, &error_);
      case ScalarType::Int8: return scatter<std::int8_t>(data, n, layers_, inner_, i_, l_, o_, binarize_, &error_);
      case ScalarType::UInt16: return scatter<std::uint16_t>(data, n, layers_, inner_, i_, l_, o_, binarize_, &error_);
      case ScalarType::Int16: return scatter<std::int16_t>(data, n, layers_, inner_, i_, l_, o_, binarize_, &error_);
      case ScalarType::UInt32: return scatter<std::uint32_t>(data, n, layers_, inner_, i_, l_, o_, binarize_, &error_);
      case ScalarType::Int32: return scatter<std::int32_t>(data, n, layers_, inner_, i_, l_, o_, binarize_, &error_);
      case ScalarType::Float32: return scatter<float>(data, n, layers_, inner_, i_, l_, o_, binarize_, &error_);
      case ScalarType::Float64: return scatter<double>(data, n, layers_, inner_, i_, l_, o_, binarize_, &error_);
    }
    return false;
  }
  std::string error() const override { return error_; }

 private:
  // Slicer's layout (uint8, layer axis fastest): whole voxels at a time, 3x faster than the
  // element-wise path; a voxel split across two writes goes element-wise.
  bool writeInterleavedBytes(const std::uint8_t* data, std::size_t n) {
    const std::size_t layerCount = layers_.size();
    std::size_t e = 0;
    auto one = [&](std::size_t count) {
      return scatter<std::uint8_t>(data + e, count, layers_, inner_, i_, l_, o_, false, &error_);
    };
    if (l_ != 0) {
      const std::size_t head = std::min(n, layerCount - static_cast<std::size_t>(l_));
      if (!one(head)) return false;
      e += head;
    }
    const std::size_t voxels = (n - e) / layerCount;
    if (layerCount == 2) {
      std::uint8_t* a = layers_[0] + o_;
      std::uint8_t* b = layers_[1] + o_;
      for (std::size_t v = 0; v < voxels; ++v) {
        a[v] = data[e + 2 * v];
        b[v] = data[e + 2 * v + 1];
      }
    } else {
      for (std::size_t v = 0; v < voxels; ++v)
        for (std::size_t l = 0; l < layerCount; ++l) layers_[l][o_ + v] = data[e + v * layerCount + l];
    }
    o_ += voxels;
    e += voxels * layerCount;
    return e == n || one(n - e);
  }

  std::vector<std::uint8_t*> layers_;
  std::uint64_t inner_;
  ScalarType type_;
  bool binarize_;
  std::uint64_t i_ = 0, l_ = 0, o_ = 0;
  std::string error_;
};

}  // namespace

void attachSegNrrdMetadata(const std::shared_ptr<const Segmentation>& segmentation, SegNrrdMetadata metadata) {
  std::lock_guard<std::mutex> lock(gRegistryMutex);
  for (auto it = gRegistry.begin(); it != gRegistry.end();)  // forget segmentations that are gone
    it = it->second.owner.expired() ? gRegistry.erase(it) : std::next(it);
  if (segmentation) gRegistry[segmentation.get()] = {segmentation, std::move(metadata)};
}

SegNrrdMetadata segNrrdMetadataOf(const Segmentation* segmentation) {
  std::lock_guard<std::mutex> lock(gRegistryMutex);
  const auto it = gRegistry.find(segmentation);
  // A dead entry may share the address of a new segmentation: check it is still the same one.
  if (it == gRegistry.end() || it->second.owner.lock().get() != segmentation) return {};
  return it->second.metadata;
}

bool isSegNrrdHeader(const NrrdHeaderText& text) {
  for (const auto& kv : text.keyValues)
    if (startsWith(kv.first, "Segment0_") || startsWith(kv.first, "Segmentation_")) return true;
  return false;
}

SegNrrdTable readSegNrrdTable(const NrrdHeaderText& text) {
  SegNrrdTable table;
  std::map<std::string, std::string> kv;
  std::map<int, std::map<std::string, std::string>> perSegment;
  for (const auto& [key, value] : text.keyValues) {
    int index = 0;
    std::string suffix;
    if (splitSegmentKey(key, &index, &suffix)) perSegment[index].emplace(suffix, value);
    else kv.emplace(key, value);
  }
  table.legacy = kv.count("Segmentation_Extent") > 0;
  for (const auto& [key, value] : kv) {
    // Written fresh by the writer (representation names are fixed; legacy extent is obsolete).
    if (key == "Segmentation_Extent" || key == "Segmentation_MasterRepresentation" ||
        key == "Segmentation_SourceRepresentation")
      continue;
    table.metadata.fields[key] = value;
  }
  // Slicer counts segments while SegmentN_ID exists; a Name alone is accepted too.
  std::set<std::string> ids;
  for (int n = 0; perSegment.count(n) && (perSegment[n].count("ID") || perSegment[n].count("Name")); ++n) {
    auto& f = perSegment[n];
    Segment s;
    s.id = f.count("ID") ? f["ID"] : "";
    if (s.id.empty() || ids.count(s.id)) s.id = "Segment_" + std::to_string(n + 1);
    ids.insert(s.id);
    s.name = f.count("Name") ? f["Name"] : s.id;
    const Color fallback = kPalette[n % (sizeof kPalette / sizeof kPalette[0])];
    s.color = parseColor(f.count("Color") ? f["Color"] : (f.count("DefaultColor") ? f["DefaultColor"] : ""), fallback);
    std::int64_t v = 1;
    // Slicer's defaults: label 1 (vtkSegment's default), layer = segment index.
    // Out-of-range numbers become -1, which finishSegmentTable reports, instead of wrapping.
    auto toInt = [](std::int64_t x) { return x < 0 || x > 1000000 ? -1 : static_cast<int>(x); };
    s.labelValue = table.legacy || !f.count("LabelValue") || !parseInt64(f["LabelValue"], &v) ? 1 : toInt(v);
    s.layer = table.legacy || !f.count("Layer") || !parseInt64(f["Layer"], &v) ? n : toInt(v);
    applyMaterialFields(s, f, &table.warnings);
    for (const auto& [suffix, value] : f)
      if (suffix != "ID" && suffix != "Name" && suffix != "Color" && suffix != "DefaultColor" &&
          suffix != "LabelValue" && suffix != "Layer" && suffix != "Extent" && suffix != kMaterialKey &&
          suffix != kHardnessKey && suffix != kCriticalKey)
        table.metadata.segmentFields[s.id][suffix] = value;
    table.segments.push_back(s);
  }
  return table;
}

void finishSegmentTable(Segmentation& segmentation, SegNrrdTable& table) {
  std::vector<Segment> kept;
  for (const Segment& s : table.segments) {
    if (s.layer < 0 || s.layer >= segmentation.layerCount() || s.labelValue < 1 || s.labelValue > 255) {
      table.warnings.push_back({"invalid-segment", "segment '" + s.name + "' refers to layer " + std::to_string(s.layer) +
                                                       ", label " + std::to_string(s.labelValue) + ", which the file's " +
                                                       std::to_string(segmentation.layerCount()) +
                                                       " 8-bit layer(s) cannot hold; it is left out"});
      continue;
    }
    kept.push_back(s);
  }
  if (kept.empty()) {
    // No segment table (or none of its segments can exist): one segment per label present,
    // named as Slicer names them. Also what reading back a written file gives, since a file
    // without usable segments is written without any.
    for (int l = 0; l < segmentation.layerCount(); ++l) {
      std::array<bool, 256> present{};
      const Volume& layer = segmentation.layer(l);
      const std::uint8_t* p = layer.data<std::uint8_t>();
      for (std::size_t v = 0; v < layer.voxelCount(); ++v) present[p[v]] = true;
      for (int label = 1; label < 256; ++label) {
        if (!present[label]) continue;
        Segment s;
        s.id = s.name = "Segment_" + std::to_string(label) + (l ? "_layer" + std::to_string(l) : "");
        s.labelValue = label;
        s.layer = l;
        s.color = kPalette[kept.size() % (sizeof kPalette / sizeof kPalette[0])];
        applyTissueDefaults(s);
        kept.push_back(s);
      }
    }
  }
  table.segments = kept;
  segmentation.segments() = kept;
}

bool labelsToLayer(const Volume& labels, Volume& layer, bool binarize, std::string* why) {
  std::uint8_t* out = layer.data<std::uint8_t>();
  const std::size_t n = labels.voxelCount();
  return dispatchScalars(labels, [&](const auto* p) {
    for (std::size_t v = 0; v < n; ++v) {
      if (!isLabel(p[v])) {
        *why = "voxel " + std::to_string(v) + " has label value " + formatGeneral(static_cast<double>(p[v]), 10) +
               ", which an 8-bit label layer cannot hold; 3D Slicer segmentations use whole numbers 0..255";
        return false;
      }
      const auto label = static_cast<std::uint8_t>(p[v]);
      out[v] = binarize && label ? 1 : label;
    }
    return true;
  });
}

std::unique_ptr<PayloadSink> makeLayerScatterSink(Segmentation& segmentation, const NrrdLayout& layout,
                                                  ScalarType fileType, bool binarize) {
  std::vector<std::uint8_t*> layers;
  for (int l = 0; l < segmentation.layerCount(); ++l) layers.push_back(segmentation.layer(l).data<std::uint8_t>());
  return std::make_unique<LayerScatterSink>(std::move(layers), layout.innerCount, fileType, binarize);
}

std::map<std::string, std::string> segNrrdFields(const Segmentation& segmentation, const SegNrrdMetadata& metadata) {
  std::map<std::string, std::string> out;
  const ImageGeometry& g = segmentation.geometry();
  // Extents from the data: per layer, the bounding box of every label in one pass.
  std::vector<std::array<std::array<int, 6>, 256>> boxes(static_cast<std::size_t>(segmentation.layerCount()));
  for (int l = 0; l < segmentation.layerCount(); ++l) {
    for (auto& b : boxes[l]) b = {g.dims[0], -1, g.dims[1], -1, g.dims[2], -1};
    const std::uint8_t* p = segmentation.layer(l).data<std::uint8_t>();
    std::size_t at = 0;
    for (int k = 0; k < g.dims[2]; ++k)
      for (int j = 0; j < g.dims[1]; ++j)
        for (int i = 0; i < g.dims[0]; ++i, ++at) {
          if (!p[at]) continue;
          auto& b = boxes[l][p[at]];
          b[0] = std::min(b[0], i), b[1] = std::max(b[1], i);
          b[2] = std::min(b[2], j), b[3] = std::max(b[3], j);
          b[4] = std::min(b[4], k), b[5] = std::max(b[5], k);
        }
  }
  std::set<std::string> usedIds;
  const auto& segments = segmentation.segments();
  for (std::size_t n = 0; n < segments.size(); ++n) {
    const Segment& s = segments[n];
    const std::string prefix = "Segment" + std::to_string(n) + "_";
    std::string id = s.id;
    if (id.empty() || usedIds.count(id)) id = "Segment_" + std::to_string(n + 1);
    usedIds.insert(id);
    const auto extra = metadata.segmentFields.find(s.id);
    if (extra != metadata.segmentFields.end())
      for (const auto& [suffix, value] : extra->second) out[prefix + suffix] = value;
    out[prefix + "Color"] = formatGeneral(s.color.r, 6) + " " + formatGeneral(s.color.g, 6) + " " + formatGeneral(s.color.b, 6);
    // Names and colours set here are deliberate: Slicer must not regenerate them from terminology.
    out.emplace(prefix + "ColorAutoGenerated", "0");
    out.emplace(prefix + "NameAutoGenerated", "0");
    out.emplace(prefix + "Tags", "");
    std::array<int, 6> b{0, -1, 0, -1, 0, -1};
    if (s.layer >= 0 && s.layer < segmentation.layerCount() && s.labelValue > 0 && s.labelValue < 256 &&
        boxes[s.layer][s.labelValue][1] >= 0)
      b = boxes[s.layer][s.labelValue];
    out[prefix + "Extent"] = std::to_string(b[0]) + " " + std::to_string(b[1]) + " " + std::to_string(b[2]) + " " +
                             std::to_string(b[3]) + " " + std::to_string(b[4]) + " " + std::to_string(b[5]);
    out[prefix + kCriticalKey] = s.critical ? "1" : "0";
    out[prefix + kHardnessKey] = formatGeneral(s.hardness, 6);
    out[prefix + kMaterialKey] = tissueMaterialKey(s.material);
    out[prefix + "ID"] = id;
    out[prefix + "LabelValue"] = std::to_string(s.labelValue);
    out[prefix + "Layer"] = std::to_string(s.layer);
    out[prefix + "Name"] = s.name;
  }
  for (const auto& [key, value] : metadata.fields) out[key] = value;
  out.emplace("Segmentation_ContainedRepresentationNames", "Binary labelmap|");
  out.emplace("Segmentation_ReferenceImageExtentOffset", "0 0 0");
  if (!out.count("Segmentation_ConversionParameters")) {
    // Slicer's reference geometry parameter: IJK-to-RAS row-major, then the extent, ';'-separated.
    std::string geometry;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        double x = r == 3 ? (c == 3 ? 1.0 : 0.0)
                          : (c < 3 ? g.direction[r * 3 + c] * g.spacing[c] : g.origin[r]);
        if (r < 2) x = -x;  // LPS -> RAS
        geometry += nrrdFormatDouble(x == 0 ? 0.0 : x) + ";";
      }
    for (int a = 0; a < 3; ++a) geometry += "0;" + std::to_string(g.dims[a] - 1) + ";";
    out["Segmentation_ConversionParameters"] =
        "Reference image geometry|" + geometry + "|Image geometry description string determining the geometry "
        "of the labelmap that is created in course of conversion. Can be copied from a volume, using the button.&";
  }
  out["Segmentation_MasterRepresentation"] = "Binary labelmap";
  out["Segmentation_SourceRepresentation"] = "Binary labelmap";
  return out;
}

}  // namespace fivrs
