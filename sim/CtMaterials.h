#pragma once
// Drilling a plain CT: material straight from Hounsfield units when no segmentation exists.
// Each voxel's material fraction rises from air to soft tissue (a voxel half air, half tissue
// at the skin or an air cell's wall is half full: partial voxels become fractional occupancy),
// and its material class, which sets the hardness, follows its density: soft tissue, cancellous
// bone, cortical bone, dense (otic capsule) bone. The classes become the segments of a derived
// segmentation on the CT's grid, so the drilling code, the recorder and the views need nothing
// new; none of them is critical (a CT alone names no nerve or vessel).
//
// The default table (HU bounds and hardness): air -1000 HU, soft tissue from 0 HU; classes
// from clinical CT ranges (fat and soft tissue -100..300 HU, cancellous bone 300..800 HU,
// cortical bone 800..1600 HU, the otic capsule and the densest cortex above 1600 HU, as
// temporal-bone CT shows it); hardness the same classes as for named segments (soft tissue
// 0.35, bone 1.0, otic capsule 1.4), cancellous bone between (0.7). Editable as JSON
// (CtMaterialTable::fromJson; `fivrs-cli drill --ct-materials FILE.json`, the README).
#include <memory>
#include <string>
#include <vector>

#include "core/Dataset.h"

namespace fivrs::sim {

struct CtMaterialClass {
  std::string name;
  double minHu = 0.0;  // from this density up to the next class's
  double hardness = 1.0;
};

struct CtMaterialTable {
  double airHu = -1000.0;     // no material
  double tissueHu = 0.0;      // full material from here up (linear in between)
  std::vector<CtMaterialClass> classes;  // ascending minHu; voxels below the first are the first

  static CtMaterialTable defaults();
  // From JSON {"air_hu": -1000, "tissue_hu": 0, "classes": [{"name": ..., "min_hu": ...,
  // "hardness": ...}, ...]}; false with *error saying which field is wrong.
  static bool fromJson(const std::string& text, CtMaterialTable* table, std::string* error);
  std::string toJson() const;
  // "" when usable, else what is wrong (order, ranges, hardness > 0, 1-254 classes).
  std::string problem() const;
};

// Whether `dataset` can be drilled from its densities: a scalar image in Hounsfield units (a CT:
// modality CT, or signed values reaching down to air). "" when it can, else why not.
std::string ctDrillProblem(const Dataset& dataset);

// The CT with a derived segmentation (one segment per class that occurs, named
// "<class> (CT a..b HU)", hardness from the table, not critical) and an occupancy holding each
// material voxel's fraction. Voxels less than half material are air. Throws
// std::invalid_argument with ctDrillProblem's or the table's reason.
std::shared_ptr<Dataset> drillableFromCt(const Dataset& ct, const CtMaterialTable& table = CtMaterialTable::defaults());

}  // namespace fivrs::sim
