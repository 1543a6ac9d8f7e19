// replaced by the NRRD reader
