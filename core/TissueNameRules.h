#pragma once
// Which tissue a segment is, guessed from its name by WHOLE words, for names the FIVRS anatomy
// table does not hold (3D Slicer segmentations, DICOM SEG, segments the user adds).
//
// A name is split into lowercase words at every character that is not a letter (so '_', ' ',
// '-', '+', '/', digits and brackets all separate words: "Sinus_+_Dura" is {sinus, dura},
// "Segment12" is {segment}). Substrings never count: "ica" inside "cortical" or "vertical" is not
// the ICA. The rules are tried in this order and the first that matches wins:
//   1. nerve:        nerve(s), CN ("CN VII"), chorda, ganglion, IAC, "internal auditory/acoustic
//                    canal/meatus" (its contents are the VIIth and VIIIth nerves), "spinal cord".
//                    First, so that a nerve is never bone: "Cochlear_Nerve", "Facial nerve canal".
//   2. air:          the air-filled sinuses, which are not venous: "Sinus tympani", sphenoid,
//                    maxillary, frontal, ethmoid or paranasal sinus.
//   3. vessel:       ICA, artery, carotid, sinus, dura, vein, jugular, vessel, venous, ... (the
//                    sigmoid sinus and its dura are drilled around, never into).
//   4. air:          air, EAC, lumen, cavity, antrum, lung, airway, "middle ear", "external
//                    auditory/acoustic canal/meatus" ("Mastoid air cells" is air, not mastoid bone).
//   5. otic capsule: labyrinth, cochlea, cochlear, vestibule, vestibular, semicircular, otic,
//                    aqueduct, modiolus, SCC (and LSCC/PSCC/SSCC).
//   6. bone:         bone, bony, cortical, trabecular, cancellous, malleus, incus, stapes,
//                    ossicle(s), mastoid, petrous, tegmen, skull, vertebra(l), rib(s), ...
//   7. soft tissue:  soft, tissue, muscle, skin, brain, membrane, TMJ, joint, fat, tumour,
//                    cholesteatoma, tendon, ligament, cartilage, mucosa, tensor, ...
// A name no rule matches gets nullopt; the caller decides (core/Segment.cpp: bone).
#include <optional>
#include <string>
#include <vector>

#include "Segment.h"

namespace fivrs {

// The lowercase words of a name, split as described above.
std::vector<std::string> nameWords(const std::string& name);

std::optional<TissueMaterial> tissueMaterialFromNameRules(const std::string& name);

// Bone that guards a critical structure and is critical itself: the tegmen (over the dura).
bool guardsCriticalStructure(const std::string& name);

}  // namespace fivrs
