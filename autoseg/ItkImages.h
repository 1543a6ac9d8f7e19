#pragma once
// Internal to autoseg/ (its users get no ITK include path): core volumes as ITK images with their
// full geometry (origin, spacing, LPS direction: registration works in mm), coarser copies for
// the registration levels, and the few measures the pipeline needs on them.
#include <itkImage.h>

#include "core/Volume.h"

namespace fivrs::autoseg::itkimg {

using FloatImage = itk::Image<float, 3>;
using LabelImage = itk::Image<unsigned char, 3>;

void setGeometry(itk::ImageBase<3>* image, const ImageGeometry& g);
ImageGeometry geometryOf(const itk::ImageBase<3>* image);

// Voxel values as float (any scalar type).
FloatImage::Pointer toFloatImage(const Volume& volume);
// A uint8 volume's voxels.
LabelImage::Pointer toLabelImage(const Volume& labels);

// Smoothed (Gaussian, sigma 0.4 x the new spacing) and resampled onto a grid of isotropic
// `spacing` mm covering the same box in the same directions; returns the image itself when it
// is already that fine or coarser.
FloatImage::Pointer downsample(FloatImage* image, double spacing);

// The finest voxel size of the image and the longest side of its box, in mm.
double finestSpacing(const itk::ImageBase<3>* image);
double longestSideMm(const itk::ImageBase<3>* image);

// Physical centre of the voxels brighter than `threshold` (the non-air part); throws AutosegError
// naming `what` when none is.
itk::Point<double, 3> centreAbove(const FloatImage* image, float threshold, const std::string& what);

// Normalised cross-correlation of two images on the same grid (0 when either is constant).
double correlation(const FloatImage* a, const FloatImage* b);

}  // namespace fivrs::autoseg::itkimg
