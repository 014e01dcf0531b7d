#pragma once
// The measured quantities a data set's points compare a model against.
namespace roughsphere::validation {

enum class Quantity { contact_radius, compliance };

}  // namespace roughsphere::validation
