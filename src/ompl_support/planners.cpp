#include "regrip/ompl_support/planners.hpp"

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/sbl/SBL.h>

#include <stdexcept>

namespace og = ompl::geometric;

namespace regrip::ompl_support {

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names{"RRTConnect", "BiTRRT",  "BKPIECE1", "KPIECE1",
                                              "PRM",        "LazyPRM", "RRT",      "SBL"};
  return names;
}

std::shared_ptr<ompl::base::Planner> makePlanner(const std::shared_ptr<ompl::base::SpaceInformation>& si,
                                                 const std::string& name) {
  if (name == "RRTConnect") return std::make_shared<og::RRTConnect>(si);
  if (name == "BiTRRT") return std::make_shared<og::BiTRRT>(si);
  if (name == "BKPIECE1") return std::make_shared<og::BKPIECE1>(si);
  if (name == "KPIECE1") return std::make_shared<og::KPIECE1>(si);
  if (name == "PRM") return std::make_shared<og::PRM>(si);
  if (name == "LazyPRM") return std::make_shared<og::LazyPRM>(si);
  if (name == "RRT") return std::make_shared<og::RRT>(si);
  if (name == "SBL") return std::make_shared<og::SBL>(si);
  std::string known;
  for (const auto& n : plannerNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown planner '" + name + "' (known: " + known + ")");
}

}  // namespace regrip::ompl_support
