#include "DicomScanner.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dccodec.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcmetinf.h>
#include <dcmtk/dcmdata/dcpixel.h>
#include <dcmtk/dcmdata/dcpixseq.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmdata/dcxfer.h>

#include "DcmtkAccess.h"
#include "DicomLibraries.h"
#include "EnhancedMultiframe.h"
#include "Parallel.h"

namespace fivrs::dicom {

namespace fs = std::filesystem;

namespace {

// Values larger than this stay in the file until the decoder asks for them.
constexpr Uint32 kMaxHeaderValueLength = 4096;

bool isVrCode(unsigned char a, unsigned char b) {
  static const char* const vrs[] = {"AE", "AS", "AT", "CS", "DA", "DS", "DT", "FL", "FD",
                                    "IS", "LO", "LT", "OB", "OD", "OF", "OL", "OV", "OW",
                                    "PN", "SH", "SL", "SQ", "SS", "ST", "SV", "TM", "UC",
                                    "UI", "UL", "UN", "UR", "US", "UT", "UV"};
  for (const char* vr : vrs)
    if (a == static_cast<unsigned char>(vr[0]) && b == static_cast<unsigned char>(vr[1]))
      return true;
  return false;
}

// A bare data set (no preamble) starts with a group 0002 or 0008 element: explicit VR shows a
// VR code after the tag, implicit VR a small 32-bit length.
bool plausibleBareDataset(const unsigned char* b, std::size_t n) {
  if (n < 8) return false;
  const unsigned groupLe = b[0] | (b[1] << 8);
  const unsigned groupBe = (b[0] << 8) | b[1];
  if (groupLe == 0x0002 || groupLe == 0x0008) {
    if (isVrCode(b[4], b[5])) return true;
    const unsigned long len = b[4] | (b[5] << 8) | (static_cast<unsigned long>(b[6]) << 16) |
                              (static_cast<unsigned long>(b[7]) << 24);
    return len < 0x10000;
  }
  return groupBe == 0x0008 && isVrCode(b[4], b[5]);
}

bool iequals(const std::string& a, const std::string& b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// DICOMDIR file IDs are upper case (CS), media written on other systems often are not:
// resolve each path component case-insensitively when the exact one does not exist.
fs::path resolveReferencedFile(const fs::path& base, const std::string& fileId) {
  fs::path exact = base, loose = base;
  bool looseOk = true;
  std::size_t start = 0;
  while (start <= fileId.size()) {
    const std::size_t end = std::min(fileId.find('\\', start), fileId.size());
    std::string part = fileId.substr(start, end - start);
    start = end + 1;
    if (part.empty()) continue;
    exact /= part;
    if (looseOk) {
      std::error_code ec;
      fs::path next = loose / part;
      if (!fs::exists(next, ec)) {
        looseOk = false;
        for (fs::directory_iterator it(loose, ec), e; !ec && it != e; it.increment(ec))
          if (iequals(it->path().filename().string(), part)) {
            next = it->path();
            looseOk = true;
            break;
          }
      }
      loose = next;
    }
    if (end == fileId.size()) break;
  }
  return looseOk ? loose : exact;
}

bool collectDicomDir(const std::string& path, std::vector<std::string>* files,
                     std::string* error) {
  DcmFileFormat ff;
  if (ff.loadFile(path.c_str()).bad()) {
    *error = "cannot read the DICOMDIR '" + path + "': not a readable DICOM file; open the "
             "folder that holds the images instead";
    return false;
  }
  DcmSequenceOfItems* records = nullptr;
  if (ff.getDataset()->findAndGetSequence(DCM_DirectoryRecordSequence, records).bad() ||
      !records) {
    *error = "'" + path + "' has no directory records; it is not a usable DICOMDIR, open the "
             "folder that holds the images instead";
    return false;
  }
  const fs::path base = fs::path(path).parent_path();
  for (unsigned long i = 0; i < records->card(); ++i) {
    const std::string id = getString(*records->getItem(i), DCM_ReferencedFileID);
    if (!id.empty()) files->push_back(resolveReferencedFile(base, id).string());
  }
  return true;
}

std::string sopClassName(const std::string& uid) {
  const char* name = dcmFindNameOfUID(uid.c_str());
  return name ? name : uid;
}

// Fills the geometry of every frame of a classic (non-enhanced) image from its top level.
void readClassicFrames(DcmItem& ds, DicomFile* f) {
  DicomFrame base;
  base.hasPosition = getNumbers(ds, DCM_ImagePositionPatient, &base.position);
  base.hasOrientation = getNumbers(ds, DCM_ImageOrientationPatient, &base.orientation);
  base.hasPixelSpacing = getNumbers(ds, DCM_PixelSpacing, &base.pixelSpacing) ||
                         getNumbers(ds, DCM_ImagerPixelSpacing, &base.pixelSpacing);
  if (base.hasPixelSpacing && !(base.pixelSpacing[0] > 0 && base.pixelSpacing[1] > 0)) {
    base.hasPixelSpacing = false;
    base.pixelSpacing = {1, 1};
  }
  getNumber(ds, DCM_SliceThickness, 0, &base.sliceThickness);
  if (!getNumber(ds, DCM_RescaleSlope, 0, &base.rescaleSlope) || base.rescaleSlope == 0)
    base.rescaleSlope = 1;
  getNumber(ds, DCM_RescaleIntercept, 0, &base.rescaleIntercept);
  base.echoKey = getString(ds, DCM_EchoNumbers);
  base.temporalKey = getString(ds, DCM_TemporalPositionIdentifier);
  if (base.temporalKey.empty()) base.temporalKey = getString(ds, DCM_TriggerTime);
  base.acquisitionKey = getString(ds, DCM_AcquisitionNumber);
  base.instanceNumber = getInt(ds, DCM_InstanceNumber, 0);
  getNumber(ds, DCM_SpacingBetweenSlices, 0, &f->spacingBetweenSlices);

  f->hasFirstFramePosition = base.hasPosition;
  f->firstFramePosition = base.position;
  f->frames.assign(static_cast<std::size_t>(f->numberOfFrames), base);
  for (int i = 0; i < f->numberOfFrames; ++i) {
    DicomFrame& fr = f->frames[static_cast<std::size_t>(i)];
    fr.frameIndex = i;
    // One top-level position describes the first frame only; the others have none.
    if (f->numberOfFrames > 1) fr.hasPosition = false;
  }
}

void readPixelDescription(DcmFileFormat& ff, DicomFile* f) {
  DcmDataset& ds = *ff.getDataset();
  const E_TransferSyntax xfer = ds.getOriginalXfer();
  f->transferSyntax = static_cast<int>(xfer);
  f->transferSyntaxUid = getString(*ff.getMetaInfo(), DCM_TransferSyntaxUID);
  const DcmXfer x(xfer);
  if (f->transferSyntaxUid.empty()) f->transferSyntaxUid = x.getXferID();
  f->encapsulated = x.isEncapsulated();

  f->rows = getInt(ds, DCM_Rows, 0);
  f->columns = getInt(ds, DCM_Columns, 0);
  f->samplesPerPixel = getInt(ds, DCM_SamplesPerPixel, 1);
  f->bitsAllocated = getInt(ds, DCM_BitsAllocated, 0);
  f->bitsStored = getInt(ds, DCM_BitsStored, f->bitsAllocated);
  f->highBit = getInt(ds, DCM_HighBit, f->bitsStored - 1);
  f->pixelRepresentation = getInt(ds, DCM_PixelRepresentation, 0);
  f->planarConfiguration = getInt(ds, DCM_PlanarConfiguration, 0);
  f->photometric = getString(ds, DCM_PhotometricInterpretation);
  f->numberOfFrames = std::max(1, getInt(ds, DCM_NumberOfFrames, 1));

  DcmElement* pixels = nullptr;
  f->hasPixelData = ds.findAndGetElement(DCM_PixelData, pixels).good() && pixels;
  if (f->hasPixelData && !f->encapsulated) f->pixelDataLength = pixels->getLength();

  // The transfer syntax is known to DCMTK but may still lack a decoder here.
  const std::string uid = f->transferSyntaxUid;
  const bool jpeg2000 = uid == UID_JPEG2000LosslessOnlyTransferSyntax ||
                        uid == UID_JPEG2000TransferSyntax ||
                        uid == UID_JPEG2000Part2MulticomponentImageCompressionLosslessOnlyTransferSyntax ||
                        uid == UID_JPEG2000Part2MulticomponentImageCompressionTransferSyntax;
  if (xfer == EXS_Unknown) {
    f->transferSyntaxProblem = "transfer syntax " + uid + " is unknown to this reader";
  } else if (f->encapsulated && !jpeg2000 &&
             !DcmCodecList::canChangeCoding(xfer, EXS_LittleEndianExplicit)) {
    f->transferSyntaxProblem = std::string("transfer syntax ") + x.getXferName() + " (" + uid +
                               ") has no decoder in this build";
  }
}

// How many frames the pixel data of a file holds, from what is really there: native data by its
// length (never more than the file's own size: a truncated file may declare more), deflated data
// by deflate's 1032:1 limit on the file, encapsulated data by its fragments (a fragment never
// holds more than one frame, PS3.5 A.4).
struct FramesPresent {
  std::uint64_t complete = 0;
  bool partial = false;  // and the start of one more (the decoder keeps its rows, `truncated`)
};

FramesPresent framesPresent(DcmDataset& ds, const DicomFile& f) {
  DcmElement* pixels = nullptr;
  if (ds.findAndGetElement(DCM_PixelData, pixels).bad() || !pixels) return {};
  if (f.encapsulated) {
    DcmPixelData* px = dynamic_cast<DcmPixelData*>(pixels);
    DcmPixelSequence* seq = nullptr;
    if (!px || px->getEncapsulatedRepresentation(static_cast<E_TransferSyntax>(f.transferSyntax), nullptr, seq).bad() ||
        !seq)
      return {};
    return {seq->card() > 0 ? seq->card() - 1 : 0, false};  // item 0 is the basic offset table
  }
  std::error_code ec;
  const std::uintmax_t fileSize = fs::file_size(f.path, ec);
  std::uint64_t bytes = f.pixelDataLength;
  if (!ec) {
    const bool deflated = f.transferSyntax == EXS_DeflatedLittleEndianExplicit;
    bytes = std::min<std::uint64_t>(bytes, deflated ? static_cast<std::uint64_t>(fileSize) * 1032 : fileSize);
  }
  const std::uint64_t frame = f.frameBytes();
  if (frame == 0) return {};
  return {bytes / frame, bytes % frame != 0};
}

// Bounds NumberOfFrames by the frames present, before any per-frame allocation. False with
// f->error when a multi-frame file does not hold even its first frame: its header is wrong (a
// single frame cut short is kept; the decoder reports it).
bool boundFrames(DcmDataset& ds, DicomFile* f) {
  const FramesPresent p = framesPresent(ds, *f);
  const std::uint64_t present = p.complete + (p.partial ? 1 : 0);
  if (present >= static_cast<std::uint64_t>(f->numberOfFrames) || f->numberOfFrames == 1) return true;
  const std::string frame = std::to_string(f->columns) + "x" + std::to_string(f->rows);
  const std::string claim = "NumberOfFrames is " + std::to_string(f->numberOfFrames) + " but its ";
  const std::string holds = f->encapsulated ? "encapsulated pixel data has " + std::to_string(p.complete) + " fragment(s)"
                                            : "pixel data holds " + std::to_string(p.complete) + " " + frame +
                                                  " frame(s)" + (p.partial ? " and part of one more" : "");
  if (p.complete == 0) {
    f->error = claim + holds + ", not even the first frame; the header is wrong or the file is truncated";
    return false;
  }
  f->framesProblem = fs::path(f->path).filename().string() + ": " + claim + holds + "; only those are loaded";
  f->numberOfFrames = static_cast<int>(present);
  return true;
}

}  // namespace

bool DicomScanner::sniff(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  unsigned char b[132];
  in.read(reinterpret_cast<char*>(b), sizeof b);
  const std::size_t n = static_cast<std::size_t>(in.gcount());
  if (n >= 132 && std::memcmp(b + 128, "DICM", 4) == 0) return true;
  return plausibleBareDataset(b, n);
}

bool DicomScanner::collectFiles(const std::string& path, std::vector<std::string>* files,
                                std::string* error) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    *error = "cannot open '" + path + "': no such file or folder; check the path";
    return false;
  }
  if (fs::is_directory(st)) {
    fs::recursive_directory_iterator it(path, fs::directory_options::skip_permission_denied, ec),
        end;
    for (; !ec && it != end; it.increment(ec)) {
      std::error_code fec;
      // Hidden folders are not part of the data: a retrieval keeps series still arriving or cut
      // short there (io/pacs/IncomingFolder.h), version control and OS caches live there.
      const std::string name = it->path().filename().string();
      if (it->is_directory(fec) && !name.empty() && name[0] == '.') {
        it.disable_recursion_pending();
        continue;
      }
      if (it->is_regular_file(fec)) files->push_back(it->path().string());
    }
    if (ec) {
      *error = "cannot list the folder '" + path + "': " + ec.message() +
               "; check its permissions";
      return false;
    }
    std::sort(files->begin(), files->end());
    return true;
  }
  if (iequals(fs::path(path).filename().string(), "DICOMDIR"))
    return collectDicomDir(path, files, error);
  // A DICOMDIR under another name is recognised by its meta header. (Not loadFileUntilTag:
  // DCMTK 3.6.7 dereferences an empty element list when the first tag already stops it.)
  initDicomLibraries();
  DcmFileFormat probe;
  if (sniff(path) &&
      probe.loadFile(path.c_str(), EXS_Unknown, EGL_noChange, kMaxHeaderValueLength,
                     ERM_metaOnly).good() &&
      getString(*probe.getMetaInfo(), DCM_MediaStorageSOPClassUID) ==
          UID_MediaStorageDirectoryStorage)
    return collectDicomDir(path, files, error);
  files->push_back(path);
  return true;
}

DicomFile DicomScanner::readHeader(const std::string& path, bool keepDataset) {
  initDicomLibraries();
  DicomFile f;
  f.path = path;
  try {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      f.error = "file is missing or not a regular file";
      return f;
    }
    if (!sniff(path)) {
      f.error = "not a DICOM file (no 'DICM' marker and no DICOM data set at its start)";
      f.notDicom = true;
      return f;
    }
    auto owner = std::make_shared<DcmFileFormat>();
    DcmFileFormat& ff = *owner;
    const OFCondition c = ff.loadFile(path.c_str(), EXS_Unknown, EGL_noChange,
                                      kMaxHeaderValueLength, ERM_autoDetect);
    DcmDataset& ds = *ff.getDataset();
    // A file cut short inside its pixels still has a usable header: keep it (the decoder
    // reports the truncation); anything else unreadable is an error.
    DcmElement* pixels = nullptr;
    const bool headerUsable = ds.findAndGetElement(DCM_PixelData, pixels).good() &&
                              ds.tagExists(DCM_Rows);
    if (c.bad() && !headerUsable) {
      f.error = std::string("not readable as DICOM: ") + c.text();
      return f;
    }
    DcmMetaInfo& meta = *ff.getMetaInfo();
    f.sopClassUid = getString(ds, DCM_SOPClassUID);
    if (f.sopClassUid.empty()) f.sopClassUid = getString(meta, DCM_MediaStorageSOPClassUID);
    if (f.sopClassUid == UID_MediaStorageDirectoryStorage ||
        ds.tagExists(DCM_DirectoryRecordSequence)) {
      f.isDicomDir = true;
      return f;
    }
    f.sopInstanceUid = getString(ds, DCM_SOPInstanceUID);
    f.seriesUid = getString(ds, DCM_SeriesInstanceUID);
    f.studyUid = getString(ds, DCM_StudyInstanceUID);
    f.frameOfReferenceUid = getString(ds, DCM_FrameOfReferenceUID);
    f.modality = getString(ds, DCM_Modality);
    f.seriesDescription = getString(ds, DCM_SeriesDescription);
    f.seriesNumber = getString(ds, DCM_SeriesNumber);
    f.studyDescription = getString(ds, DCM_StudyDescription);
    f.studyDate = getString(ds, DCM_StudyDate);
    f.imageType = getString(ds, DCM_ImageType);
    f.patientName = getString(ds, DCM_PatientName);
    f.patientId = getString(ds, DCM_PatientID);
    f.rescaleType = getString(ds, DCM_RescaleType);
    f.characterSet = getString(ds, DCM_SpecificCharacterSet);
    readPixelDescription(ff, &f);
    if (f.sopClassUid == UID_SegmentationStorage) {
      // 1-bit frames of labels, not an image: io/dicomseg reads them onto the series they name.
      f.notAnImage = "a segmentation (DICOM SEG) of another series";
      return f;
    }
    if (!f.hasPixelData) {
      const bool floatPixels = ds.tagExists(DcmTagKey(0x7fe0, 0x0008)) ||
                               ds.tagExists(DcmTagKey(0x7fe0, 0x0009));
      f.notAnImage = floatPixels
                         ? "floating-point pixel data (parametric map), which is not supported"
                         : "no pixel data: " + sopClassName(f.sopClassUid);
      return f;
    }
    if (f.rows <= 0 || f.columns <= 0 || f.rows > 65535 || f.columns > 65535 || f.samplesPerPixel < 1 ||
        f.samplesPerPixel > 4 ||
        (f.bitsAllocated != 8 && f.bitsAllocated != 16 && f.bitsAllocated != 32) ||
        f.bitsStored < 1 || f.bitsStored > f.bitsAllocated || f.highBit < f.bitsStored - 1 ||
        f.highBit >= f.bitsAllocated) {
      f.error = "image attributes are inconsistent (Rows " + std::to_string(f.rows) +
                ", Columns " + std::to_string(f.columns) + ", BitsAllocated " +
                std::to_string(f.bitsAllocated) + ", BitsStored " +
                std::to_string(f.bitsStored) + ", HighBit " + std::to_string(f.highBit) + ", SamplesPerPixel " +
                std::to_string(f.samplesPerPixel) + ")";
      return f;
    }
    const int claimedFrames = f.numberOfFrames;
    if (!boundFrames(ds, &f)) return f;
    f.enhanced = EnhancedMultiframe::isEnhanced(ds);
    if (f.enhanced) {
      std::string why;
      if (!EnhancedMultiframe::readFrames(ds, claimedFrames, &f, &why)) {
        f.error = "enhanced multi-frame functional groups are unreadable: " + why;
        return f;
      }
    } else {
      readClassicFrames(ds, &f);
    }
    if (keepDataset) f.dataset = std::move(owner);
  } catch (const std::exception& e) {
    f.error = std::string("reading the header failed: ") + e.what();
  }
  return f;
}

std::vector<DicomFile> DicomScanner::readHeaders(const std::vector<std::string>& files,
                                                 int threads, const std::atomic<bool>* cancel,
                                                 const Progress& progress, bool keepDatasets) {
  const bool keep = keepDatasets && files.size() <= kKeepDatasetsUpTo;
  initDicomLibraries();
  std::vector<DicomFile> out(files.size());
  std::mutex progressMutex;
  int done = 0;
  parallelFor(files.size(), threads, [&](std::size_t i, int) {
    if (cancel && cancel->load()) {
      out[i].path = files[i];
      out[i].error = "cancelled";
      return;
    }
    out[i] = readHeader(files[i], keep);
    if (progress) {
      std::lock_guard<std::mutex> lock(progressMutex);
      progress(++done, static_cast<int>(files.size()));
    }
  });
  return out;
}

}  // namespace fivrs::dicom
