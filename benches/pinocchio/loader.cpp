// Parses the URDF with Pinocchio's URDF parser (libpinocchio_parsers from the
// `pin` wheel) and hands the model back as Pinocchio's own text serialisation
// (boost text archive, 17 significant digits: round-trips doubles exactly).
//
// This file is built into its own shared library (libur10loader.so) WITHOUT
// -march=native and with hidden visibility: it shares Eigen objects with the
// precompiled wheel libraries, which are built for generic x86-64 (16-byte
// Eigen alignment). ur10.cpp rebuilds the Model from the text, so its own
// Eigen layout (32/64-byte alignment under -march=native) and its own copies
// of Pinocchio's inline functions never meet the library's (linking this
// object straight into the -march=native executable merges the two ABIs'
// inline ModelTpl members and crashes).
#include <string>

#include "pinocchio/multibody.hpp"
#include "pinocchio/parsers/urdf.hpp"
#include "pinocchio/serialization.hpp"

__attribute__((visibility("default"))) std::string load_urdf_as_text(const std::string & path)
{
  pinocchio::Model model;
  pinocchio::urdf::buildModel(path, model);
  return model.saveToString();
}

// The same with a free-flyer root joint (JointModelFreeFlyer) above the
// URDF's root link: q = [x y z qx qy qz qw, joints], v = [v; w] in the root
// link's frame, then the joint rates (quadruped.cpp).
__attribute__((visibility("default"))) std::string load_urdf_free_flyer_as_text(const std::string & path)
{
  pinocchio::Model model;
  pinocchio::urdf::buildModel(path, pinocchio::JointModelFreeFlyer(), model);
  return model.saveToString();
}
