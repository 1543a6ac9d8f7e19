#pragma once
// Writes synthetic DICOM files with DCMTK for the reader's tests: every property the reader
// must handle (order, gaps, tilt, encodings, rescale, broken files) is set explicitly here, so
// each test controls exactly one thing.
#include <array>
#include <functional>
#include <string>
#include <vector>

namespace fivrs::test {

struct SynthImage {
  std::string sopClassUid = "1.2.840.10008.5.1.4.1.1.2";  // CT Image Storage
  std::string modality = "CT";
  std::string studyUid = "1.2.826.0.1.3680043.2.1125.77.1";
  std::string seriesUid = "1.2.826.0.1.3680043.2.1125.77.1.1";
  std::string sopInstanceUid;  // generated when empty
  std::string seriesDescription = "SYNTH AXIAL";
  std::string seriesNumber = "3";
  std::string patientName = "Doe^Jane";  // must never show up in a Dataset
  std::string patientId = "PID-4711";
  std::string photometric = "MONOCHROME2";
  int rows = 6, columns = 8;
  int frames = 1;
  int bitsAllocated = 16, bitsStored = 16;
  bool isSigned = true;
  bool writePosition = true;
  std::array<double, 3> position{0, 0, 0};
  std::array<double, 6> orientation{1, 0, 0, 0, 1, 0};
  std::array<double, 2> pixelSpacing{0.5, 0.7};  // DICOM order: between rows, between columns
  int instanceNumber = 1;
  std::string echoNumber;
  bool writeRescale = false;
  double slope = 1, intercept = 0;
  // Stored value of pixel (i = column, j = row, frame f).
  std::function<long(int i, int j, int f)> value = [](int i, int j, int f) {
    return i + 10 * j + 100 * f;
  };
  bool pixelData = true;
  long pixelCount = -1;  // >= 0: write only this many samples (truncated pixel data)
  // Not empty: NumberOfFrames as written (a lying header), after the pixels of `frames` frames
  // were encoded (an encapsulated transfer syntax then holds one fragment per real frame).
  std::string claimedFrames;
};

// Transfer syntax by DCMTK's E_TransferSyntax value (RLE Lossless is encoded with DCMTK's RLE
// codec); datasetOnly drops preamble and meta header.
bool writeImage(const SynthImage& img, const std::string& path, int transferSyntax,
                bool datasetOnly = false, std::string* error = nullptr);
bool writeImage(const SynthImage& img, const std::string& path, std::string* error = nullptr);

// An Enhanced MR Image object: per-frame PlanePositionSequence positions (in the given order),
// shared orientation, pixel measures and rescale. Pixel value of frame f at (i, j): img.value.
bool writeEnhancedMr(const SynthImage& img, const std::vector<std::array<double, 3>>& positions,
                     const std::string& path, std::string* error = nullptr);

// A Basic Text SR document (no pixels) in the given series.
bool writeTextReport(const std::string& seriesUid, const std::string& path,
                     std::string* error = nullptr);

// A DICOMDIR at dir/DICOMDIR indexing the files (paths relative to dir, DICOM file-ID style).
bool writeDicomDir(const std::string& dir, const std::vector<std::string>& relativeFiles,
                   std::string* error = nullptr);

// Raw pixel samples of a file as DCMTK reads them (decompressing when needed), as doubles;
// for checks independent of the reader's frame-by-frame decoding path.
bool readAllSamples(const std::string& path, std::vector<double>* samples, std::string* error = nullptr);

}  // namespace fivrs::test
