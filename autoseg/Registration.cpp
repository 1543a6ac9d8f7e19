#include "Registration.h"

#include <itkAffineTransform.h>
#include <itkDiffeomorphicDemonsRegistrationFilter.h>
#include <itkDisplacementFieldTransform.h>
#include <itkEuler3DTransform.h>
#include <itkImageRegistrationMethodv4.h>
#include <itkMattesMutualInformationImageToImageMetricv4.h>
#include <itkMultiResolutionPDEDeformableRegistration.h>
#include <itkNearestNeighborInterpolateImageFunction.h>
#include <itkRegistrationParameterScalesFromPhysicalShift.h>
#include <itkRegularStepGradientDescentOptimizerv4.h>
#include <itkResampleImageFilter.h>

#include <chrono>
#include <cstdio>

#include "AutosegTypes.h"

namespace fivrs::autoseg::itkimg {

namespace {

using Metric = itk::MattesMutualInformationImageToImageMetricv4<FloatImage, FloatImage>;
using Rigid = itk::Euler3DTransform<double>;
using Affine = itk::AffineTransform<double, 3>;

Metric::Pointer mattes() {
  auto metric = Metric::New();
  metric->SetNumberOfHistogramBins(32);
  // Gradients of the (already smoothed) images are computed on the fly at the sampled points
  // instead of a gradient image per level: fewer passes over the volume.
  metric->SetUseMovingImageGradientFilter(false);
  metric->SetUseFixedImageGradientFilter(false);
  return metric;
}

// Two levels: half resolution with 1 mm of smoothing, then the registration grid itself.
template <typename Registration>
void setLevelsAndSampling(Registration* reg, double samplingFraction) {
  typename Registration::ShrinkFactorsArrayType shrink(2);
  shrink[0] = 2;
  shrink[1] = 1;
  typename Registration::SmoothingSigmasArrayType sigmas(2);
  sigmas[0] = 1.0;
  sigmas[1] = 0.0;
  reg->SetNumberOfLevels(2);
  reg->SetShrinkFactorsPerLevel(shrink);
  reg->SetSmoothingSigmasPerLevel(sigmas);
  reg->SetSmoothingSigmasAreSpecifiedInPhysicalUnits(true);
  reg->SetMetricSamplingStrategy(Registration::RANDOM);
  reg->SetMetricSamplingPercentage(samplingFraction);
  reg->MetricSamplingReinitializeSeed(20261220);  // the same answer on every run
}

template <typename Registration>
void run(Registration* reg, const std::string& stage, const std::string& atlasName) {
  try {
    reg->Update();
  } catch (const itk::ExceptionObject& e) {
    const std::string what = e.GetDescription();
    if (what.find("outside") != std::string::npos)
      throw AutosegError("the " + stage + " registration of atlas '" + atlasName +
                         "' failed: the atlas and the target do not overlap (" + what +
                         "); check that both show the same region");
    throw AutosegError("the " + stage + " registration of atlas '" + atlasName + "' failed: " + what);
  }
}

// A gradient-descent stage of a linear transform, learning rate from the physical shift of the
// parameters (rotations and translations on one scale), step shrinking on reversals.
template <typename Transform>
void linearStage(FloatImage* target, FloatImage* atlas, Transform* transform, int iterations, double samplingFraction,
                 const std::string& stage, const std::string& atlasName) {
  using Registration = itk::ImageRegistrationMethodv4<FloatImage, FloatImage, Transform>;
  auto metric = mattes();
  auto scales = itk::RegistrationParameterScalesFromPhysicalShift<Metric>::New();
  scales->SetMetric(metric);
  auto optimizer = itk::RegularStepGradientDescentOptimizerv4<double>::New();
  optimizer->SetScalesEstimator(scales);
  optimizer->SetDoEstimateLearningRateOnce(true);
  optimizer->SetMinimumStepLength(1e-3);
  optimizer->SetRelaxationFactor(0.6);
  optimizer->SetNumberOfIterations(static_cast<itk::SizeValueType>(iterations));
  optimizer->SetReturnBestParametersAndValue(true);
  auto reg = Registration::New();
  reg->SetFixedImage(target);
  reg->SetMovingImage(atlas);
  reg->SetMetric(metric);
  reg->SetOptimizer(optimizer);
  reg->SetInitialTransform(transform);
  reg->InPlaceOn();
  setLevelsAndSampling(reg.GetPointer(), samplingFraction);
  run(reg.GetPointer(), stage, atlasName);
}

using FieldTransform = itk::DisplacementFieldTransform<double, 3>;
using Field = FieldTransform::DisplacementFieldType;

// Diffeomorphic demons (symmetric forces, ITK's MultiResolutionPDEDeformableRegistration over
// three levels) between the target and the atlas already warped by the affine transform onto the
// target's grid. Demons compares intensities directly, which holds here: the atlas image is
// synthesized in the target's HU. (A B-spline stage with ITK's v4 metric was tried first: with
// the affine as moving initial transform the metric builds the composite's dense Jacobian at
// every sample, several minutes on a 48^3 test volume.)
FieldTransform::Pointer demonsStage(FloatImage* target, FloatImage* atlas, Affine* affine, const RegistrationPlan& plan,
                                    const std::string& atlasName) {
  auto affineOnly = CompositeTransform::New();
  affineOnly->AddTransform(affine);
  auto prewarped = warpIntensity(atlas, affineOnly, target);

  using Demons = itk::DiffeomorphicDemonsRegistrationFilter<FloatImage, FloatImage, Field>;
  auto demons = Demons::New();
  demons->SetUseGradientType(Demons::GradientType::Symmetric);
  demons->SetMaximumUpdateStepLength(plan.demonsMaxStepVoxels);
  demons->SetSmoothDisplacementField(true);
  demons->SetStandardDeviations(plan.demonsSigmaVoxels);
  demons->SetSmoothUpdateField(false);
  demons->SetUseFirstOrderExp(false);
  using MultiResolution = itk::MultiResolutionPDEDeformableRegistration<FloatImage, FloatImage, Field, float>;
  auto multi = MultiResolution::New();
  multi->SetRegistrationFilter(demons);
  multi->SetNumberOfLevels(3);
  unsigned iterations[3] = {static_cast<unsigned>(plan.demonsIterations[0]), static_cast<unsigned>(plan.demonsIterations[1]),
                            static_cast<unsigned>(plan.demonsIterations[2])};
  multi->SetNumberOfIterations(iterations);
  multi->SetFixedImage(target);
  multi->SetMovingImage(prewarped);
  run(multi.GetPointer(), "deformable", atlasName);
  auto transform = FieldTransform::New();
  Field::Pointer field = multi->GetOutput();
  field->DisconnectPipeline();
  transform->SetDisplacementField(field);
  return transform;
}

}  // namespace

CompositeTransform::Pointer registerAtlas(FloatImage* target, FloatImage* atlas, const RegistrationPlan& plan,
                                          const std::string& atlasName) {
  auto t0 = std::chrono::steady_clock::now();
  auto done = [&](const char* stage) {
    const auto now = std::chrono::steady_clock::now();
    char line[96];
    std::snprintf(line, sizeof line, "  %s %.1f s", stage, std::chrono::duration<double>(now - t0).count());
    if (plan.log) plan.log(line);
    t0 = now;
  };
  auto rigid = Rigid::New();
  rigid->SetCenter(centreAbove(target, -500.0f, "the target"));
  linearStage<Rigid>(target, atlas, rigid, plan.rigidIterations, plan.samplingFraction, "rigid", atlasName);
  done("rigid");

  auto affine = Affine::New();
  affine->SetCenter(rigid->GetCenter());
  affine->SetMatrix(rigid->GetMatrix());
  affine->SetTranslation(rigid->GetTranslation());
  if (plan.affine)
    linearStage<Affine>(target, atlas, affine, plan.affineIterations, plan.samplingFraction, "affine", atlasName);
  done("affine");

  auto composite = CompositeTransform::New();
  composite->AddTransform(affine);
  // CompositeTransform applies the last added first: target point -> demons field -> affine -> atlas.
  if (plan.deformable) {
    composite->AddTransform(demonsStage(target, atlas, affine, plan, atlasName));
    done("demons");
  }
  return composite;
}

FloatImage::Pointer warpIntensity(FloatImage* atlas, const CompositeTransform* transform, const FloatImage* target) {
  auto resample = itk::ResampleImageFilter<FloatImage, FloatImage>::New();
  resample->SetInput(atlas);
  resample->SetTransform(transform);
  resample->SetOutputParametersFromImage(target);
  resample->SetDefaultPixelValue(-1000.0f);
  resample->Update();
  FloatImage::Pointer out = resample->GetOutput();
  out->DisconnectPipeline();
  return out;
}

LabelImage::Pointer warpLabels(LabelImage* labels, const CompositeTransform* transform, const itk::ImageBase<3>* target) {
  auto resample = itk::ResampleImageFilter<LabelImage, LabelImage>::New();
  resample->SetInput(labels);
  resample->SetTransform(transform);
  resample->SetInterpolator(itk::NearestNeighborInterpolateImageFunction<LabelImage, double>::New());
  resample->SetOutputParametersFromImage(target);
  resample->SetDefaultPixelValue(0);
  resample->Update();
  LabelImage::Pointer out = resample->GetOutput();
  out->DisconnectPipeline();
  return out;
}

}  // namespace fivrs::autoseg::itkimg
