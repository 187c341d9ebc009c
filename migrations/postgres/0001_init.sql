-- nullpath store, version 1 (PostgreSQL). Keep in step with
-- ../sqlite/0001_init.sql: the same tables and columns; only the binary
-- column type differs (BYTEA here, BLOB there).

-- Registered robots: the registration body (InlineRobotSpec JSON) by its
-- content-derived id.
CREATE TABLE robots (
    id TEXT PRIMARY KEY,
    spec TEXT NOT NULL,
    created_ms BIGINT NOT NULL
);

-- Named scenes: nullpath's scene JSON (obstacles) by name.
CREATE TABLE scenes (
    name TEXT PRIMARY KEY,
    spec TEXT NOT NULL,
    updated_ms BIGINT NOT NULL
);

-- Stored plans. id: UUID v7 text (time-ordered: the listing's cursor).
-- report: the report JSON; result, csv, view: zstd of the plan's JSON answer,
-- its CSV and its viewer answer (samples with geometry); stored_bytes: the
-- sum of the four stored lengths (what retention counts).
CREATE TABLE plans (
    id TEXT PRIMARY KEY,
    created_ms BIGINT NOT NULL,
    name TEXT NOT NULL,
    robot TEXT NOT NULL,
    spec TEXT NOT NULL,
    report TEXT NOT NULL,
    result BYTEA NOT NULL,
    csv BYTEA NOT NULL,
    view BYTEA NOT NULL,
    samples BIGINT NOT NULL,
    stored_bytes BIGINT NOT NULL
);
