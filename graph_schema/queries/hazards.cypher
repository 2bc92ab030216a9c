// The hazard rules with the categories and objects they involve.
// @mode read
MATCH (h:Hazard)
OPTIONAL MATCH (h)-[:HAZARD_WITH]->(x:Entity)
WITH h, collect(x.name) AS involves
RETURN h.name AS name, h.severity AS severity, properties(h) AS properties, involves
ORDER BY name
