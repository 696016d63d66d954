#include "contact/pair_classifier.hpp"

namespace abut::contact {

bool frictional(const ContactPair& pair) {
  return pair.tangentialLaw() != nullptr && pair.tangentialLaw()->coefficient() > 0.0;
}

void SetPairTrialState(ContactPair& pair, double penetration, const Vector& slip) {
  auto& law = pair.normalLaw();
  if (!law.broken()) law.SetTrialPenetration(penetration);
  if (auto* tl = pair.tangentialLaw()) tl->SetTrialSlip(slip);
}

PairStatus classifyPair(const ContactPair& pair, double penetration, double p, const Vector& slip,
                        double status_tolerance) {
  const auto& law = pair.normalLaw();
  PairStatus st;
  if (law.broken() || law.trialBroken()) {
    st.normal = NormalState::kBroken;
    return st;
  }
  if (penetration <= 0.0) return st;
  st.normal = NormalState::kContact;
  st.segment = law.piecewise().segment(penetration);
  if (!frictional(pair) || !(p > 0.0)) return st;
  const auto& tl = *pair.tangentialLaw();
  const Vector ds = slip - tl.slip();
  if (ds.lpNorm<Eigen::Infinity>() > status_tolerance) {
    st.tangential = TangentialState::kSlip;
    Eigen::Index face = 0;
    (tl.directions().transpose() * ds).maxCoeff(&face);
    st.slip_face = static_cast<int>(face);
  } else {
    st.tangential = TangentialState::kStick;
  }
  return st;
}

}  // namespace abut::contact
