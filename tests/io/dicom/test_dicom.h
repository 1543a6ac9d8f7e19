#pragma once
// Tests of the DICOM reader (io/dicom): real files from shared/data (test_dicom.cpp) and
// synthetic series written with DCMTK into temporary folders (test_dicom_synthetic.cpp for
// geometry and grouping, test_dicom_inputs.cpp for encodings and broken inputs,
// test_dicom_frames.cpp for NumberOfFrames against the pixel data present).
#include <QObject>
#include <QTemporaryDir>

#include <string>

#include "core/Dataset.h"
#include "io/common/LoadResult.h"

class TestDicom : public QObject {
  Q_OBJECT

 private slots:
  // Real data
  void mrSeriesFolder();
  void mrSeriesSingleFile();
  void progressIsReportedAndCancels();
  void explicitBigEqualsSeriesSlice();
  void everyTransferSyntaxLoads_data();
  void everyTransferSyntaxLoads();
  void compressedMatchesDcmtkDecoding_data();
  void compressedMatchesDcmtkDecoding();
  void jpeg2000MatchesDcm2niix();
  void looksLikeDicomOnRealFiles();
  void browserScan();

  // Synthetic series
  void sortsByPositionNotInstanceNumber();
  void missingSlicesKeepPositions();
  void gantryTiltIsCorrectedNotOblique();
  void twoSeriesInOneFolder();
  void mixedOrientationsSplit();
  void radialSetRejected();
  void duplicatePositionKeptOnce();
  void multiEchoSplitsByEcho();
  void bigEndianAndDeflatedEqualLittleEndian();
  void fileWithoutMetaHeader();
  void rescaleToHounsfield();
  void rescaleFractionalGivesFloat();
  void rescaleBeyondInt16GivesFloat();
  void withoutPixelDataRejected();
  void reportRejected();
  void truncatedPixelData();
  void truncatedFile();
  void dicomDir();
  void enhancedMultiframeMr();
  void irregularBeyondToleranceSplits();
  void seriesOption();
  void monochrome1Noted();
  void noPatientDataInDataset();
  void hugeHeaderRefused();
  void garbageNeverCrashes();

  // NumberOfFrames bounded by the pixel data present (test_dicom_frames.cpp)
  void frameCountBoundedByPixelData_data();
  void frameCountBoundedByPixelData();
  void multiFrameLoadsExactly_data();
  void multiFrameLoadsExactly();
  void multiFrameWithoutOneFrameRefused();
  void enhancedClaimsMoreFramesThanData();

 private:
  QTemporaryDir tmp_;
  std::string dir(const char* name) const;  // a fresh folder under tmp_
};

// Helpers shared by both source files.
const fivrs::Warning* findWarning(const fivrs::Dataset& d, const std::string& code);
std::string warningCodes(const fivrs::Dataset& d);
std::string describe(const fivrs::LoadResult& r);
