#include "LabelFusion.h"

#include <itkLabelVotingImageFilter.h>

#include <array>

#include "AutosegTypes.h"
#include "ItkImages.h"

namespace fivrs::autoseg {

namespace {

constexpr unsigned char kUndecided = 255;

// The tied labels of one voxel: most votes, then the largest summed weight.
unsigned char breakTie(const std::vector<const uint8_t*>& maps, const std::vector<double>& weights, std::size_t n) {
  std::array<int, 256> count{};
  std::array<double, 256> weight{};
  for (std::size_t a = 0; a < maps.size(); ++a) {
    ++count[maps[a][n]];
    weight[maps[a][n]] += weights[a];
  }
  int best = 0;
  for (int l = 1; l < 255; ++l)
    if (count[l] > count[best] || (count[l] == count[best] && weight[l] > weight[best])) best = l;
  return static_cast<unsigned char>(best);
}

}  // namespace

FusedLabels fuseByMajorityVote(const std::vector<const Volume*>& votes, const std::vector<double>& weights, int labelCount) {
  if (votes.empty()) throw AutosegError("label fusion needs at least one atlas's labels");
  if (weights.size() != votes.size()) throw AutosegError("label fusion needs one weight per atlas");
  if (labelCount < 1 || labelCount > 254) throw AutosegError("label fusion takes 1 to 254 structures");
  const ImageGeometry& g = votes.front()->geometry();
  std::vector<const uint8_t*> maps;
  for (const Volume* v : votes) {
    if (!v->geometry().sameGrid(g) || v->scalarType() != ScalarType::UInt8)
      throw AutosegError("label fusion: the atlases' labels are not uint8 maps on one grid");
    maps.push_back(v->data<uint8_t>());
  }
  for (double w : weights)
    if (!(w > 0)) throw AutosegError("label fusion: atlas weights must be positive");

  using Voting = itk::LabelVotingImageFilter<itkimg::LabelImage, itkimg::LabelImage>;
  auto voting = Voting::New();
  for (std::size_t a = 0; a < votes.size(); ++a) voting->SetInput(static_cast<unsigned>(a), itkimg::toLabelImage(*votes[a]));
  voting->SetLabelForUndecidedPixels(kUndecided);
  voting->Update();
  const unsigned char* voted = voting->GetOutput()->GetBufferPointer();

  FusedLabels out;
  out.labels = Volume(g, ScalarType::UInt8);
  out.voxels.assign(static_cast<std::size_t>(labelCount) + 1, 0);
  out.confidence.assign(static_cast<std::size_t>(labelCount) + 1, 0.0);
  uint8_t* dst = out.labels.data<uint8_t>();
  const double n = static_cast<double>(maps.size());
  for (std::size_t i = 0; i < g.voxelCount(); ++i) {
    const unsigned char l = voted[i] == kUndecided ? breakTie(maps, weights, i) : voted[i];
    dst[i] = l;
    if (l > labelCount) continue;  // a label value outside the table: kept, not counted
    ++out.voxels[l];
    int agree = 0;
    for (const uint8_t* m : maps) agree += m[i] == l ? 1 : 0;
    out.confidence[l] += agree / n;
  }
  for (std::size_t l = 0; l < out.confidence.size(); ++l)
    out.confidence[l] = out.voxels[l] ? out.confidence[l] / static_cast<double>(out.voxels[l]) : 0.0;
  return out;
}

}  // namespace fivrs::autoseg
