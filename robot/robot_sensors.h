#pragma once

#include "kb/knowledge_base.h"
#include "kb/sensor_source.h"

namespace yalta::robot {

// The sensors a plan reads on a real robot (`*bras1.min_clearance`, control.md §1),
// computed over the knowledge base that the robot's topics keep up to date. The
// simulated world's own sensors know its grasps; here the plan's facts say them: an
// effector and what it holds (holds E O) do not count for each other. Installs itself
// in the KB; the KB must outlive it.
class RobotSensors : public kb::SensorSource {
public:
    explicit RobotSensors(kb::KnowledgeBase &kb);
    ~RobotSensors() override;
    RobotSensors(const RobotSensors &) = delete;
    RobotSensors &operator=(const RobotSensors &) = delete;

    bool provides(const std::string &object, const std::string &quantity) const override;
    std::optional<expr::Value> sense(const std::string &object,
                                     const std::string &quantity) const override;

private:
    bool holdsEither(const std::string &a, const std::string &b) const;

    kb::KnowledgeBase &m_kb;
};

} // namespace yalta::robot
