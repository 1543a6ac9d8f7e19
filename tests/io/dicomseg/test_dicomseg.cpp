// DICOM SEG round trip on the real MR series (shared/data/dicom-mr-series): a segmentation made
// in code on the series' grid (an intensity threshold, a box overlapping it, a second threshold
// band) is written as a SEG, checked attribute by attribute with DCMTK, and read back with the
// same voxels per segment, names and colours. Wrong grids are refused; damaged files give errors.
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>

#include "io/DataSource.h"
#include "io/dicomseg/DicomSegReader.h"
#include "io/dicomseg/DicomSegWriter.h"
#include "io/dicomseg/SegTerminology.h"
#include "SegFixture.h"

using namespace fivrs;
using namespace fivrs::dicomseg;
using fivrs::segtest::byName;
using fivrs::segtest::maskOf;
namespace fs = std::filesystem;

namespace {

const std::string kMr = std::string(FIVRS_SHARED_DATA_DIR) + "/dicom-mr-series";

std::string attr(const std::string& file, const DcmTagKey& tag) {
  DcmFileFormat ff;
  if (ff.loadFile(file.c_str()).bad()) return "(unreadable)";
  OFString v;
  ff.getDataset()->findAndGetOFString(tag, v);
  return v.c_str();
}

}  // namespace

class TestDicomSeg : public QObject {
  Q_OBJECT
  std::shared_ptr<Dataset> mr_;
  Segmentation made_;
  QTemporaryDir dir_;
  std::string segPath_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    const LoadResult r = loadDataSource(kMr);
    QVERIFY2(r.ok(), r.error.c_str());
    mr_ = r.datasets.front();
    made_ = segtest::makeTestSegmentation(*mr_);
    // The box and "bright" overlap somewhere, else the layer test below proves nothing.
    const auto bright = maskOf(made_, made_.segments()[0]), box = maskOf(made_, made_.segments()[2]);
    std::size_t both = 0;
    for (std::size_t i = 0; i < bright.size(); ++i) both += bright[i] && box[i];
    QVERIFY(both > 0);
    segPath_ = dir_.filePath("mr.seg.dcm").toStdString();
    SegWriteOptions options;
    options.slicerTags["Segment_1"] =
        "Segmentation.Status:inprogress|TerminologyEntry:Segmentation category and type - 3D Slicer General Anatomy "
        "list~SCT^123037004^Anatomical Structure~SCT^12738006^Brain~^^~Anatomic codes - DICOM master list~^^~^^|";
    std::string error;
    QVERIFY2(writeDicomSeg(made_, kMr, segPath_, options, &error), error.c_str());
  }

  void attributesOfTheWrittenSeg() {
    const std::string mrFile = kMr + "/brain_001.dcm";
    QCOMPARE(attr(segPath_, DCM_Modality), std::string("SEG"));
    QCOMPARE(attr(segPath_, DCM_SOPClassUID), std::string(UID_SegmentationStorage));
    QCOMPARE(attr(segPath_, DCM_StudyInstanceUID), attr(mrFile, DCM_StudyInstanceUID));
    QCOMPARE(attr(segPath_, DCM_FrameOfReferenceUID), attr(mrFile, DCM_FrameOfReferenceUID));
    QCOMPARE(attr(segPath_, DCM_PatientID), attr(mrFile, DCM_PatientID));
    QVERIFY(!attr(segPath_, DCM_SeriesInstanceUID).empty());
    QVERIFY(attr(segPath_, DCM_SeriesInstanceUID) != attr(mrFile, DCM_SeriesInstanceUID));
    DcmFileFormat ff;
    QVERIFY(ff.loadFile(segPath_.c_str()).good());
    DcmDataset& ds = *ff.getDataset();
    DcmItem* ref = nullptr;
    QVERIFY(ds.findAndGetSequenceItem(DCM_ReferencedSeriesSequence, ref, 0).good());
    OFString refSeries;
    ref->findAndGetOFString(DCM_SeriesInstanceUID, refSeries);
    QCOMPARE(std::string(refSeries.c_str()), attr(mrFile, DCM_SeriesInstanceUID));
    DcmSequenceOfItems* refImages = nullptr;
    QVERIFY(ref->findAndGetSequence(DCM_ReferencedInstanceSequence, refImages).good());
    QCOMPARE(int(refImages->card()), 20);
    DcmSequenceOfItems* segments = nullptr;
    QVERIFY(ds.findAndGetSequence(DCM_SegmentSequence, segments).good());
    QCOMPARE(int(segments->card()), 3);
    OFString label, algo, category;
    segments->getItem(0)->findAndGetOFString(DCM_SegmentLabel, label);
    segments->getItem(0)->findAndGetOFString(DCM_SegmentAlgorithmType, algo);
    DcmItem* type = nullptr;
    segments->getItem(0)->findAndGetSequenceItem(DCM_SegmentedPropertyTypeCodeSequence, type, 0);
    QVERIFY(type);
    type->findAndGetOFString(DCM_CodeMeaning, category);
    QCOMPARE(std::string(label.c_str()), std::string("bright"));
    QCOMPARE(std::string(algo.c_str()), std::string("MANUAL"));
    QCOMPARE(std::string(category.c_str()), std::string("Brain"));  // from the Slicer tag
    DcmItem* generic = nullptr;
    segments->getItem(2)->findAndGetSequenceItem(DCM_SegmentedPropertyCategoryCodeSequence, generic, 0);
    QVERIFY(generic);
    OFString tissue;
    generic->findAndGetOFString(DCM_CodeValue, tissue);
    QCOMPARE(std::string(tissue.c_str()), std::string("85756007"));
    // Only slices holding a segment's voxels are frames: "band" starts at slice 5, the box has 8.
    std::size_t expected = 0;
    for (const Segment& s : made_.segments()) {
      const auto m = maskOf(made_, s);
      const std::size_t plane = 256 * 256;
      for (int k = 0; k < 20; ++k) {
        bool any = false;
        for (std::size_t i = 0; i < plane && !any; ++i) any = m[plane * std::size_t(k) + i];
        expected += any;
      }
    }
    QCOMPARE(attr(segPath_, DCM_NumberOfFrames), std::to_string(expected));
    DcmItem* frame0 = nullptr;
    QVERIFY(ds.findAndGetSequenceItem(DCM_PerFrameFunctionalGroupsSequence, frame0, 0).good());
    QVERIFY(frame0->tagExists(DCM_PlanePositionSequence));
    QVERIFY(frame0->tagExists(DCM_SegmentIdentificationSequence));
    QVERIFY(frame0->tagExists(DCM_DerivationImageSequence));
  }

  void readsBackTheSameSegments() {
    for (bool withReference : {true, false}) {
      const SegReadResult r = readDicomSeg(segPath_, withReference ? &mr_->geometry() : nullptr);
      QVERIFY2(r.segmentation, r.error.c_str());
      QCOMPARE(r.onReferenceGrid, withReference);
      QCOMPARE(r.referencedSeriesUids.size(), std::size_t(1));
      QCOMPARE(r.referencedSeriesUids.front(), mr_->id);
      const Segmentation& back = *r.segmentation;
      QCOMPARE(int(back.segments().size()), 3);
      // The overlap forces a second layer; the two disjoint threshold segments share the first.
      QCOMPARE(back.layerCount(), 2);
      for (const Segment& s : made_.segments()) {
        const Segment* b = byName(back, s.name);
        QVERIFY2(b, s.name.c_str());
        QVERIFY(std::abs(b->color.r - s.color.r) < 0.01 && std::abs(b->color.g - s.color.g) < 0.01 &&
                std::abs(b->color.b - s.color.b) < 0.01);
        if (withReference) {
          QVERIFY(back.geometry().sameGrid(mr_->geometry()));
          QVERIFY(maskOf(back, *b) == maskOf(made_, s));
        } else {
          // The grid spans the frames: compare voxel by voxel through physical positions.
          const ImageGeometry& g = back.geometry();
          const auto mine = maskOf(made_, s), theirs = maskOf(back, *b);
          std::size_t inMine = 0, inTheirs = 0, agree = 0;
          for (std::size_t n = 0; n < mine.size(); ++n) inMine += mine[n];
          for (int k = 0; k < g.dims[2]; ++k)
            for (int j = 0; j < g.dims[1]; ++j)
              for (int i = 0; i < g.dims[0]; ++i) {
                if (!theirs[g.linearIndex(i, j, k)]) continue;
                ++inTheirs;
                const Index3 at = mr_->geometry().physicalToNearestIndex(g.indexToPhysical({double(i), double(j), double(k)}));
                agree += mr_->geometry().contains(at) && mine[mr_->geometry().linearIndex(at[0], at[1], at[2])];
              }
          QCOMPARE(inTheirs, inMine);
          QCOMPARE(agree, inMine);
        }
      }
    }
  }

  void refusesAnotherGrid() {
    ImageGeometry g = mr_->geometry();
    g.spacing[0] *= 1.5;
    Segmentation other(g, 1);
    other.layer(0).data<std::uint8_t>()[0] = 1;
    Segment s;
    s.name = "x";
    other.segments().push_back(s);
    std::string error;
    QVERIFY(!writeDicomSeg(other, kMr, dir_.filePath("bad.dcm").toStdString(), {}, &error));
    QVERIFY2(error.find("not on the grid") != std::string::npos && error.find(kMr) != std::string::npos, error.c_str());
    error.clear();
    QVERIFY(!writeDicomSeg(made_, dir_.path().toStdString() + "/nothing-here", dir_.filePath("bad.dcm").toStdString(), {}, &error));
    QVERIFY(!error.empty());
  }

  // Slicer saves seg.nrrd files cropped to the segments' extent: such a crop of the series'
  // voxels is written on the whole grid; one shifted by half a voxel is refused.
  void aCropOfTheSeriesGridIsWrittenWhole() {
    const ImageGeometry& g = mr_->geometry();
    const Index3 lo{80, 70, 4}, size{100, 100, 12};
    ImageGeometry part = g;
    part.dims = size;
    part.origin = g.indexToPhysical({double(lo[0]), double(lo[1]), double(lo[2])});
    Segmentation crop(part, made_.layerCount());
    for (int l = 0; l < made_.layerCount(); ++l)
      for (int k = 0; k < size[2]; ++k)
        for (int j = 0; j < size[1]; ++j)
          for (int i = 0; i < size[0]; ++i)
            crop.layer(l).data<std::uint8_t>()[part.linearIndex(i, j, k)] =
                made_.layer(l).data<std::uint8_t>()[g.linearIndex(i + lo[0], j + lo[1], k + lo[2])];
    crop.segments() = made_.segments();
    const std::string out = dir_.filePath("crop.dcm").toStdString();
    std::string error;
    QVERIFY2(writeDicomSeg(crop, kMr, out, {}, &error), error.c_str());
    const SegReadResult r = readDicomSeg(out, &g);
    QVERIFY2(r.segmentation, r.error.c_str());
    QVERIFY(r.onReferenceGrid);
    for (const Segment& s : made_.segments()) {
      const auto whole = maskOf(made_, s), back = maskOf(*r.segmentation, *byName(*r.segmentation, s.name));
      std::size_t differ = 0, inside = 0;
      for (int k = 0; k < g.dims[2]; ++k)
        for (int j = 0; j < g.dims[1]; ++j)
          for (int i = 0; i < g.dims[0]; ++i) {
            const bool in = i >= lo[0] && i < lo[0] + size[0] && j >= lo[1] && j < lo[1] + size[1] && k >= lo[2] &&
                            k < lo[2] + size[2];
            const std::size_t n = g.linearIndex(i, j, k);
            differ += back[n] != (in && whole[n]);
            inside += in && whole[n];
          }
      QCOMPARE(differ, std::size_t(0));
      QVERIFY(inside > 0);
    }
    part.origin = g.indexToPhysical({lo[0] + 0.5, double(lo[1]), double(lo[2])});
    Segmentation shifted(part, 1);
    shifted.layer(0).data<std::uint8_t>()[0] = 1;
    Segment one;
    one.name = "one";
    shifted.segments().push_back(one);
    QVERIFY(!writeDicomSeg(shifted, kMr, out, {}, &error));
    QVERIFY2(error.find("nor a crop of it") != std::string::npos, error.c_str());
  }

  void slicerTerminology() {
    const SegTerms t = termsFromSlicerTags(
        "TerminologyEntry:ctx~SCT^123037004^Anatomical Structure~SCT^113197003^Rib~^^~x~^^~^^|");
    QCOMPARE(t.category.value, std::string("123037004"));
    QCOMPARE(t.type.meaning, std::string("Rib"));
    QCOMPARE(termsFromSlicerTags("Segmentation.Status:inprogress|").type.value, std::string("85756007"));
  }

  void truncatedFileIsAnError() {
    const auto size = fs::file_size(segPath_);
    for (std::uintmax_t keep : {std::uintmax_t(0), std::uintmax_t(200), size / 3, size - 100}) {
      const std::string cut = dir_.filePath("cut.dcm").toStdString();
      fs::copy_file(segPath_, cut, fs::copy_options::overwrite_existing);
      fs::resize_file(cut, keep);
      const SegReadResult r = readDicomSeg(cut);
      QVERIFY(!r.segmentation);
      QVERIFY2(r.error.find(cut) != std::string::npos, r.error.c_str());
    }
  }

  void degenerateOrientationIsAnError() {
    DcmFileFormat ff;
    QVERIFY(ff.loadFile(segPath_.c_str()).good());
    DcmItem* shared = nullptr;
    QVERIFY(ff.getDataset()->findAndGetSequenceItem(DCM_SharedFunctionalGroupsSequence, shared, 0).good());
    DcmItem* plane = nullptr;
    QVERIFY(shared->findAndGetSequenceItem(DCM_PlaneOrientationSequence, plane, 0).good());
    plane->putAndInsertString(DCM_ImageOrientationPatient, "0\\0\\0\\0\\0\\0");
    const std::string flat = dir_.filePath("flat.dcm").toStdString();
    QVERIFY(ff.saveFile(flat.c_str(), EXS_LittleEndianExplicit).good());
    for (const ImageGeometry* reference : {static_cast<const ImageGeometry*>(nullptr), &mr_->geometry()}) {
      const SegReadResult r = readDicomSeg(flat, reference);
      QVERIFY(!r.segmentation);
      QVERIFY2(r.error.find(flat) != std::string::npos && r.error.find("orthogonal unit") != std::string::npos, r.error.c_str());
    }
  }

  // Damaged headers (bytes overwritten before the pixel data, fixed seed): every read ends in a
  // segmentation or an error naming the file, never in a crash or an unbounded allocation.
  void damagedHeadersNeverCrash() {
    std::ifstream in(segPath_, std::ios::binary);
    const std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t headerEnd = original.size() - 256 * 256 * 43 / 8;
    QVERIFY(headerEnd > 1000 && headerEnd < original.size());
    std::uint32_t state = 12345;
    auto next = [&state] { return state = state * 1664525u + 1013904223u; };
    const std::string damaged = dir_.filePath("damaged.dcm").toStdString();
    int read = 0, refused = 0;
    for (int round = 0; round < 150; ++round) {
      std::string bytes = original;
      for (int n = 0; n < 1 + round % 8; ++n) bytes[132 + next() % (headerEnd - 132)] = static_cast<char>(next() >> 24);
      std::ofstream(damaged, std::ios::binary | std::ios::trunc) << bytes;
      const SegReadResult r = readDicomSeg(damaged, round % 2 ? &mr_->geometry() : nullptr);
      if (r.segmentation) {
        ++read;
        QVERIFY(!r.segmentation->segments().empty());
        QVERIFY(r.segmentation->geometry().voxelCount() <= 4 * mr_->geometry().voxelCount());
      } else {
        ++refused;
        QVERIFY2(r.error.find(damaged) != std::string::npos, r.error.c_str());
      }
    }
    // With this seed both outcomes occur: damage that DCMTK tolerates, and damage that is refused.
    QVERIFY(read > 0 && refused > 0);
  }

  void moreFramesThanDataIsAnError() {
    DcmFileFormat ff;
    QVERIFY(ff.loadFile(segPath_.c_str()).good());
    const int frames = std::stoi(attr(segPath_, DCM_NumberOfFrames));
    ff.getDataset()->putAndInsertString(DCM_NumberOfFrames, std::to_string(frames * 4).c_str());
    const std::string lying = dir_.filePath("lying.dcm").toStdString();
    QVERIFY(ff.saveFile(lying.c_str(), EXS_LittleEndianExplicit).good());
    const SegReadResult r = readDicomSeg(lying);
    QVERIFY(!r.segmentation);
    QVERIFY2(r.error.find("NumberOfFrames") != std::string::npos, r.error.c_str());
    // A frame naming a segment that does not exist is left out with a warning, not placed.
    DcmFileFormat ff2;
    QVERIFY(ff2.loadFile(segPath_.c_str()).good());
    DcmItem* frame0 = nullptr;
    ff2.getDataset()->findAndGetSequenceItem(DCM_PerFrameFunctionalGroupsSequence, frame0, 0);
    DcmItem* ident = nullptr;
    QVERIFY(frame0 && frame0->findAndGetSequenceItem(DCM_SegmentIdentificationSequence, ident, 0).good());
    ident->putAndInsertUint16(DCM_ReferencedSegmentNumber, 77);
    const std::string bad = dir_.filePath("badsegment.dcm").toStdString();
    QVERIFY(ff2.saveFile(bad.c_str(), EXS_LittleEndianExplicit).good());
    const SegReadResult r2 = readDicomSeg(bad, &mr_->geometry());
    QVERIFY2(r2.segmentation, r2.error.c_str());
    bool warned = false;
    for (const Warning& w : r2.warnings) warned = warned || w.message.find("segment number 77") != std::string::npos;
    QVERIFY(warned);
    // Frame 1 is the first slice of "bright": that slice is now empty, the others are kept.
    const Segment* bright = byName(*r2.segmentation, "bright");
    QVERIFY(bright);
    const auto full = maskOf(made_, made_.segments()[0]), less = maskOf(*r2.segmentation, *bright);
    const std::size_t plane = 256 * 256;
    QVERIFY(std::equal(full.begin() + plane, full.end(), less.begin() + plane));
    QVERIFY(std::count(less.begin(), less.begin() + plane, 1) == 0);
    QVERIFY(std::count(full.begin(), full.begin() + plane, 1) > 0);
  }
};

QTEST_GUILESS_MAIN(TestDicomSeg)
#include "test_dicomseg.moc"
