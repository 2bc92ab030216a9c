// Record when each sensor was last heard from (matched by name or topic); the
// validator treats a sensor silent for longer than stale_after_s as failed.
// @mode write
// @param rows list  [{sensor_id, stamp}]
UNWIND $rows AS row
MATCH (s:Sensor)
WHERE s.name = row.sensor_id OR s.topic = row.sensor_id
SET s.last_seen = CASE WHEN s.last_seen IS NULL OR s.last_seen < row.stamp
                       THEN row.stamp ELSE s.last_seen END
RETURN count(s) AS touched
