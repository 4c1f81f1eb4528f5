# A named parameter of a behaviour, as text (e.g. entrance: "1").
string key
string value
