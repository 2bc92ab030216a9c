// Action sequences over NEXT_ACTION that start at an action with the given status
// (the paper's action_sequence_query: perception_1 -> grasp_1 -> navigate_1 -> place_1).
// @mode read
// @param status string  status of the first action; the paper asks for 'pending'
MATCH path = (first:Action)-[:NEXT_ACTION*1..32]->(last:Action)
WHERE first.status = $status
RETURN [n IN nodes(path) | n.name] AS actions, length(path) AS length
ORDER BY length DESC, actions[0]
