// Replaces the sample loop of VTK's castRay(): the loop below it then does not run.
  fv_castRay();
