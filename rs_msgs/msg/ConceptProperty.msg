# One property of a perceived concept, e.g. kind "colour", value "red".
string kind
string value
