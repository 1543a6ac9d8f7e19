#include "ItkBridge.h"

#include <itkCommand.h>
#include <itkProcessObject.h>

#include <algorithm>

namespace fivrs::editor::itkbridge {

MaskImage::Pointer toItk(const BinaryMask& mask, const VoxelBox& box, bool invert) {
  auto image = MaskImage::New();
  MaskImage::RegionType region;
  MaskImage::SpacingType spacing;
  for (unsigned a = 0; a < 3; ++a) {
    region.SetSize(a, static_cast<itk::SizeValueType>(box.hi[a] - box.lo[a] + 1));
    spacing[a] = mask.geometry().spacing[a];
  }
  image->SetRegions(region);
  image->SetSpacing(spacing);
  image->Allocate();
  unsigned char* p = image->GetBufferPointer();
  for (int k = box.lo[2]; k <= box.hi[2]; ++k)
    for (int j = box.lo[1]; j <= box.hi[1]; ++j)
      for (int i = box.lo[0]; i <= box.hi[0]; ++i) *p++ = mask.at(i, j, k) != invert ? 1 : 0;
  return image;
}

namespace {

struct ProgressLink {
  itk::ProcessObject* filter;
  const Progress* progress;
  float highest;  // composite filters restart their progress per stage: never report backwards
};

void onItkProgress(itk::Object*, const itk::EventObject&, void* data) {
  auto* link = static_cast<ProgressLink*>(data);
  // Throwing here would cross ITK's worker threads: set the abort flag, which ITK's filters test
  // while they report progress (they then throw ProcessAborted from Update()).
  if (link->progress->cancelled()) {
    link->filter->AbortGenerateDataOn();
    return;
  }
  link->highest = std::max(link->highest, link->filter->GetProgress());
  link->progress->report(link->highest);
}

}  // namespace

void runFilter(itk::ProcessObject* filter, const Progress& progress) {
  progress.check();
  ProgressLink link{filter, &progress, 0.0f};
  auto command = itk::CStyleCommand::New();
  command->SetClientData(&link);
  command->SetCallback(&onItkProgress);
  const unsigned long tag = filter->AddObserver(itk::ProgressEvent(), command);
  try {
    filter->Update();
  } catch (const itk::ProcessAborted&) {
    filter->RemoveObserver(tag);
    throw EditCancelled();
  } catch (...) {
    filter->RemoveObserver(tag);
    throw;
  }
  filter->RemoveObserver(tag);
  progress.check();
}

}  // namespace fivrs::editor::itkbridge
