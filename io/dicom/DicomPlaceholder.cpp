// replaced by the DICOM reader
