    // Not reached (fv_castRay ends the ray); kept empty so VTK's compositing is gone too.
