#include "dem/ObstacleContact.hpp"

#include <stdexcept>
#include <string>

namespace riser::dem {

ObstacleContact::ObstacleContact(std::vector<core::Obstacle> obstacles) : m_obstacles(std::move(obstacles)) {
  if (m_obstacles.size() > MAX_OBSTACLES)
    throw std::invalid_argument("DEM: at most " + std::to_string(MAX_OBSTACLES) + " geometry.obstacles (contact keys)");
}

}  // namespace riser::dem
