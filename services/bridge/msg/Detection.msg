# What perception found: a person, an obstacle or an object (safeplan's own message type).
# `entity` is the EKG name; a name the EKG does not know yet is created (people and
# obstacles), an object must exist. Empty strings and negative numbers mean "not observed".
std_msgs/Header header
string kind
string entity
string location
string between_a
string between_b
float64 x
float64 y
float64 radius_m
string state
float64 fill_level
bool cleared
