#pragma once
// One-time, thread-safe set-up of DCMTK for the reader (codecs, logging, parsing limits). Every
// entry point of the reader calls it; calling it again is free.
namespace fivrs::dicom {

// - Registers DCMTK's RLE, JPEG (baseline, extended, lossless) and JPEG-LS decoders once.
// - Quiets DCMTK's console logger (it would print a line per odd element of a vendor file; we
//   report problems ourselves as warnings/errors). Set FIVRS_DICOM_LOG=1 to see DCMTK's output.
// - Makes DCMTK stop parsing a top-level data set after PixelData (dcmStopParsingAfterElement).
//   Real files carry junk after the pixels: the GE series in shared/data has 2.5 MB of zero
//   bytes after them, which DCMTK otherwise parses as 300 000 bogus elements (1.6 s per file).
//   Nothing a viewer needs follows PixelData (only trailing padding and signatures), and this
//   setting is process-wide; it only takes effect if nobody set another stop element before.
void initDicomLibraries();

}  // namespace fivrs::dicom
