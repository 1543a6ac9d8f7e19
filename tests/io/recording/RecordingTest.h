#pragma once
// test_recording: the session recorder and reader (io/recording). The binary also serves as the
// child process of the crash and disk-full tests and as the sample writer of the h5py check:
//   test_recording --child-realtime FOLDER SECONDS BATCH_SECONDS [flush]   (records in real time)
//   test_recording --child-diskfull FOLDER LIMIT_BYTES                      (RLIMIT_FSIZE)
//   test_recording --write-sample FOLDER                                    (3 files, 7 s)
#include <QObject>
#include <QtTest>

#include <string>

namespace fivrs::rectest {

int childMain(int argc, char** argv);
// The path of this test binary, for spawning it as a child.
std::string selfPath();

}  // namespace fivrs::rectest

class TestRecording : public QObject {
  Q_OBJECT
 private slots:
  // test_recording_roundtrip.cpp
  void threeBatchFilesRoundTrip();
  void metadataFromDataset();
  void metadataAttributes();
  void liveFileIsReadable();
  // test_recording_failures.cpp
  void neverOverwrites();
  void unwritableFolderKeepsDraining();
  void diskFullKeepsWrittenFilesIntact();
  void readerErrorsNameTheFile();
  // test_recording_storage.cpp
  void partialChunksWaitForTheirHold();
  void cameraChunksDecodeExactly_data();
  void cameraChunksDecodeExactly();
  void damagedLz4ChunksFailTheRead();
  // test_recording_crash.cpp
  void sigkillLosesAtMostOneSecond();
};
