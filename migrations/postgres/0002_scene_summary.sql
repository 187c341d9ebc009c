-- nullpath store, version 2 (PostgreSQL; ../sqlite/0002_scene_summary.sql is
-- the same). A scene's summary for listings ({"description", "obstacles"}
-- JSON), written with the scene, so that a listing reads no scene bodies.
-- NULL for scenes stored before version 2 (their listing parses the body).
ALTER TABLE scenes ADD COLUMN summary TEXT;
