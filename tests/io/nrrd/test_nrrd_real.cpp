// The real files in shared/data: pynrrd's encoding matrix and 3D Slicer's segmentation + CT.
#include <QDir>

#include <cmath>
#include <map>
#include <set>

#include "NrrdTest.h"
#include "io/nrrd/NrrdReader.h"
#include "io/nrrd/SegNrrdStorage.h"

using namespace fivrs;
using namespace nrrdtest;

namespace {
const std::string kEnc = "/nrrd-encodings/";
const std::string kSlicer = "/slicer-segmentation/";
}  // namespace

void TestNrrd::everyEncodingFileLoadsOrIsRejected() {
  // Rejected on purpose, with the reason the error must name.
  const std::map<std::string, std::string> rejected = {
      {"BallBinary30x30x30_byteskip_minus_five.nhdr", "byte skip"},         // only -1 or >= 0 is legal
      {"BallBinary30x30x30_nifti.nhdr", "decodes to more than"},            // NIfTI header not skipped
      {"BallBinary30x30x30.nii.gz", "not a NRRD file"},                     // data files, not headers
      {"BallBinary30x30x30.raw", "not a NRRD file"}};
  const QDir dir(QString::fromStdString(dataDir() + kEnc));
  const QStringList files = dir.entryList(QDir::Files, QDir::Name);
  QVERIFY(files.size() >= 16);
  for (const QString& f : files) {
    const std::string name = f.toStdString();
    const LoadResult r = readNrrd(dir.filePath(f).toStdString());
    const auto it = rejected.find(name);
    if (r.ok()) {
      qInfo("  loaded   %-48s %s %dx%dx%d %s", name.c_str(), r.format.c_str(), r.datasets[0]->geometry().dims[0],
            r.datasets[0]->geometry().dims[1], r.datasets[0]->geometry().dims[2],
            scalarTypeName(r.datasets[0]->image->scalarType()));
    } else {
      qInfo("  rejected %-48s %s", name.c_str(), r.error.c_str());
    }
    if (it == rejected.end()) {
      QVERIFY2(r.ok(), r.error.c_str());
    } else {
      QVERIFY2(!r.ok(), name.c_str());
      QVERIFY2(r.error.find(dir.filePath(f).toStdString()) == 0, r.error.c_str());  // path first
      QVERIFY2(r.error.find(it->second) != std::string::npos, r.error.c_str());
    }
  }
}

void TestNrrd::ballVariantsGiveIdenticalVoxels() {
  const std::vector<std::uint8_t> raw = readBytes(dataDir() + kEnc + "BallBinary30x30x30.raw");
  QCOMPARE(raw.size(), std::size_t(54000));
  for (const char* name :
       {"BallBinary30x30x30.nrrd", "BallBinary30x30x30_gz.nrrd", "BallBinary30x30x30_bz2.nrrd",
        "BallBinary30x30x30.nhdr", "BallBinary30x30x30_gz_lineskip.nrrd", "BallBinary30x30x30_byteskip_minus_one.nhdr",
        "BallBinary30x30x30_gz_byteskip_minus_one.nrrd", "BallBinary30x30x30_byteskip_minus_one_nifti.nhdr"}) {
    const auto ds = only(readNrrd(dataDir() + kEnc + name));
    QVERIFY2(ds, name);
    QCOMPARE(ds->image->scalarType(), ScalarType::Int16);
    QCOMPARE(ds->geometry().dims, (Index3{30, 30, 30}));
    QVERIFY2(ds->image->bytes() == raw, name);
    QCOMPARE(ds->format, std::string("nrrd"));
    QVERIFY(ds->warnings.empty());
  }
}

void TestNrrd::ctChestGeometry() {
  const auto ds = only(readNrrd(dataDir() + kSlicer + "CTChest4.nrrd"));
  QVERIFY(ds);
  const ImageGeometry& g = ds->geometry();
  QCOMPARE(g.dims, (Index3{128, 128, 34}));
  QCOMPARE(ds->image->scalarType(), ScalarType::Int32);  // int32 CT stays int32
  QVERIFY(std::fabs(g.spacing[0] - 3.04687595367432) < 1e-12);
  QVERIFY(std::fabs(g.spacing[1] - 3.04687595367432) < 1e-12);
  QVERIFY(std::fabs(g.spacing[2] - 10.0) < 1e-12);
  // The file is LPS already: its negative directions are kept as they are.
  const std::array<double, 9> dir{-1, 0, 0, 0, -1, 0, 0, 0, 1};
  QCOMPARE(g.direction, dir);
  QVERIFY(std::fabs(g.origin[0] - 193.09599304199222) < 1e-9);
  QVERIFY(std::fabs(g.origin[1] - 216.39599609374994) < 1e-9);
  QVERIFY(std::fabs(g.origin[2] + 340.24999999999994) < 1e-9);
  const auto [lo, hi] = ds->image->range();
  QCOMPARE(lo, -3024.0);
  QCOMPARE(hi, 3070.0);
  QVERIFY(ds->warnings.empty());
  QCOMPARE(ds->name, std::string("CTChest4"));
  QCOMPARE(ds->id, std::string("CTChest4.nrrd"));
}

void TestNrrd::slicerSegmentation() {
  const LoadResult r = readNrrd(dataDir() + kSlicer + "Segmentation.seg.nrrd");
  QCOMPARE(r.format, std::string("seg.nrrd"));
  const auto ds = only(r);
  QVERIFY(ds);
  QCOMPARE(ds->modality, std::string("SEG"));
  QCOMPARE(ds->name, std::string("Segmentation"));
  QVERIFY(ds->segmentation);
  QCOMPARE(ds->segmentation->layerCount(), 1);
  const auto ct = only(readNrrd(dataDir() + kSlicer + "CTChest4.nrrd"));
  QVERIFY(ct && ct->geometry().sameGrid(ds->geometry(), 1e-9));
  const auto& segs = ds->segmentation->segments();
  QCOMPARE(segs.size(), std::size_t(7));
  const char* names[] = {"ribs", "cervical vertebral column", "thoracic vertebral column", "lumbar vertebral column",
                         "right lung", "left lung", "tissue"};
  const std::size_t voxels[] = {8487, 1216, 2712, 3259, 34450, 33700, 154589};  // counted with Python
  const auto counts = ds->segmentation->voxelCounts();
  for (int s = 0; s < 7; ++s) {
    QCOMPARE(segs[s].name, std::string(names[s]));
    QCOMPARE(segs[s].id, "Segment_" + std::to_string(s + 1));
    QCOMPARE(segs[s].labelValue, s + 1);
    QCOMPARE(segs[s].layer, 0);
    QCOMPARE(counts[s], voxels[s]);
    QCOMPARE(segs[s].critical, isCriticalByDefault(segs[s].name));
  }
  QCOMPARE(segs[0].color, (Color{0.992157, 0.909804, 0.619608}));
  QCOMPARE(segs[4].color, (Color{0.0862745, 0.772549, 0.278431}));
  QCOMPARE(segs[6].color, (Color{0.501961, 0.682353, 0.501961}));
  // image = layer 0 labels as stored.
  QCOMPARE(ds->image->scalarType(), ScalarType::UInt8);
  QVERIFY(ds->image->bytes() == ds->segmentation->layer(0).bytes());
  // Slicer fields the model has no place for are kept for writing back.
  const SegNrrdMetadata md = segNrrdMetadataOf(ds->segmentation.get());
  QVERIFY(md.segmentFields.at("Segment_5").at("Tags").find("SCT^39607008^Lung") != std::string::npos);
  QCOMPARE(md.segmentFields.at("Segment_5").at("ColorAutoGenerated"), std::string("0"));
  QVERIFY(md.fields.at("Segmentation_ConversionParameters").find("End capping|1|Create end cap") != std::string::npos);
  QVERIFY(md.fields.at("Segmentation_ConversionParameters").find("\n0 = leave") != std::string::npos);  // unescaped
  QCOMPARE(md.fields.at("Segmentation_ReferenceImageExtentOffset"), std::string("0 0 0"));
}

void TestNrrd::smallDimensionalFiles() {
  // 1-D ascii: 27 values -> 27x1x1 with the given spacing.
  auto ds = only(readNrrd(dataDir() + kEnc + "test1d_ascii.nrrd"));
  QVERIFY(ds);
  QCOMPARE(ds->geometry().dims, (Index3{27, 1, 1}));
  QCOMPARE(ds->geometry().spacing[0], 1.0458000000000001);
  QCOMPARE(ds->image->scalarType(), ScalarType::UInt8);
  for (int i = 0; i < 27; ++i) QCOMPARE(ds->image->valueAt(i, 0, 0), double(i + 1));
  // 2-D ascii unsigned short: 3x9, row after row.
  ds = only(readNrrd(dataDir() + kEnc + "test2d_ascii.nrrd"));
  QVERIFY(ds);
  QCOMPARE(ds->geometry().dims, (Index3{3, 9, 1}));
  QCOMPARE(ds->geometry().spacing[1], 2.0);
  QCOMPARE(ds->image->scalarType(), ScalarType::UInt16);
  QCOMPARE(ds->image->valueAt(2, 8, 0), 27.0);
  // Custom key:=value fields do not disturb loading.
  ds = only(readNrrd(dataDir() + kEnc + "test_customFields.nrrd"));
  QVERIFY(ds);
  QCOMPARE(ds->image->valueAt(26, 0, 0), 27.0);
  // 4-D 1x1x1x1 double in RAS with a trailing "none" axis: one voxel, converted to LPS.
  ds = only(readNrrd(dataDir() + kEnc + "test_simple4d_raw.nrrd"));
  QVERIFY(ds);
  QCOMPARE(ds->geometry().dims, (Index3{1, 1, 1}));
  QCOMPARE(ds->image->scalarType(), ScalarType::Float64);
  QCOMPARE(ds->geometry().spacing, (Vec3{1.5, 1.5, 1.0}));
  const std::array<double, 9> dir{-1, 0, 0, 0, -1, 0, 0, 0, 1};
  QCOMPARE(ds->geometry().direction, dir);
}
