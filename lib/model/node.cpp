#include "lib/model/node.hpp"

#include "lib/core/errors.hpp"

namespace abut::inline model {

std::string_view dofName(Dof dof) {
  switch (dof) {
    case Dof::kUx: return "ux";
    case Dof::kUy: return "uy";
    case Dof::kUz: return "uz";
    case Dof::kRx: return "rx";
    case Dof::kRy: return "ry";
    case Dof::kRz: return "rz";
  }
  return "?";
}

int dofIndex(int ndof, Dof dof) {
  if (ndof == 6) return static_cast<int>(dof);
  if (ndof == 3) {
    switch (dof) {
      case Dof::kUx: return 0;
      case Dof::kUy: return 1;
      case Dof::kRz: return 2;
      default: return -1;
    }
  }
  throw InputError("<api>", "Node.ndof", std::to_string(ndof), "3 or 6");
}

Dof dofAt(int ndof, int i) {
  ABUT_ASSERT((ndof == 3 || ndof == 6) && i >= 0 && i < ndof, "ndof {} index {}", ndof, i);
  if (ndof == 6) return static_cast<Dof>(i);
  constexpr Dof planar[3] = {Dof::kUx, Dof::kUy, Dof::kRz};
  return planar[i];
}

}  // namespace abut::model
