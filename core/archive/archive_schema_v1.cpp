// Version 1 of the archive's schema (docs/archive.md lists every table and column).
#include "archive/archive_schema_sql.h"

namespace rb::archive {

const char* const kEvidenceTables[] = {"sessions",  "evidence", "runs",     "analyses",
                                       "protocols", "audit",    "approvals"};

const char* schemaV1() {
  return R"SQL(
CREATE SCHEMA rollbench;
CREATE TABLE rollbench.schema_version (
  version integer PRIMARY KEY,
  applied_utc timestamptz NOT NULL DEFAULT now(),
  software text NOT NULL);
-- The lab's settings (what push does with unsealed, damaged, unsigned sessions).
CREATE TABLE rollbench.settings (key text PRIMARY KEY, value text NOT NULL);

-- One row per archived session file, unique by the content digest of its evidence.
CREATE TABLE rollbench.sessions (
  id bigserial PRIMARY KEY,
  content_sha256 text NOT NULL UNIQUE CHECK (content_sha256 ~ '^[0-9a-f]{64}$'),
  file_sha256 text NOT NULL CHECK (file_sha256 ~ '^[0-9a-f]{64}$'),
  file_bytes bigint NOT NULL,
  file_name text NOT NULL,
  session_id text NOT NULL,
  created_utc timestamptz,
  tested_utc timestamptz,
  lab text, customer text,
  device_type text, manufacturer text, model text, serial text, firmware text,
  stand text, stand_model text, stand_serial text,
  operator text, software_version text, git_hash text,
  verdict text NOT NULL CHECK (verdict IN ('pass', 'fail', 'none')),
  error_rms_deg double precision, u_deg double precision,
  ci95_low_deg double precision, ci95_high_deg double precision, tolerance_deg double precision,
  analysis_revision integer,
  sealed boolean NOT NULL, intact boolean NOT NULL, signed boolean NOT NULL,
  marks text[] NOT NULL DEFAULT '{}',
  metadata jsonb NOT NULL,
  pushed_by text NOT NULL,
  pushed_utc timestamptz NOT NULL);
CREATE INDEX sessions_serial ON rollbench.sessions (serial, created_utc);
CREATE INDEX sessions_model ON rollbench.sessions (model, created_utc);
CREATE INDEX sessions_created ON rollbench.sessions (created_utc);
CREATE INDEX sessions_session_id ON rollbench.sessions (session_id);

-- The sealed .rbsession file itself, byte for byte. Stored uncompressed (a session's float
-- samples hardly compress, and pglz would cost the push its throughput).
CREATE TABLE rollbench.evidence (
  session_pk bigint PRIMARY KEY REFERENCES rollbench.sessions (id),
  file bytea NOT NULL);
ALTER TABLE rollbench.evidence ALTER COLUMN file SET STORAGE EXTERNAL;

CREATE TABLE rollbench.runs (
  session_pk bigint NOT NULL REFERENCES rollbench.sessions (id),
  run_id bigint NOT NULL,
  kind text NOT NULL, name text, status text NOT NULL, status_detail text,
  started_utc text, ended_utc text, program jsonb,
  PRIMARY KEY (session_pk, run_id));
CREATE TABLE rollbench.analyses (
  session_pk bigint NOT NULL REFERENCES rollbench.sessions (id),
  analysis_id bigint NOT NULL,
  run_id bigint NOT NULL, kind text NOT NULL, revision integer NOT NULL, parent_id bigint,
  created_utc text, actor text, reason text,
  error_rms_deg double precision, u_deg double precision,
  parameters jsonb, result jsonb, software_version text,
  PRIMARY KEY (session_pk, analysis_id));
CREATE TABLE rollbench.protocols (
  session_pk bigint NOT NULL REFERENCES rollbench.sessions (id),
  protocol_id text NOT NULL,
  issued_utc text, language text, authorised_by text, replaces text, amendment_reason text,
  document_sha256 text, signed boolean NOT NULL, signer text, self_signed boolean NOT NULL,
  PRIMARY KEY (session_pk, protocol_id));
CREATE TABLE rollbench.audit (
  session_pk bigint NOT NULL REFERENCES rollbench.sessions (id),
  entry_id bigint NOT NULL,
  time_utc text, actor text, action text, detail text, hash text,
  PRIMARY KEY (session_pk, entry_id));

-- QA's approvals: a row with who, when and why; never an edit of the evidence.
CREATE TABLE rollbench.approvals (
  id bigserial PRIMARY KEY,
  session_pk bigint NOT NULL REFERENCES rollbench.sessions (id),
  decision text NOT NULL CHECK (decision IN ('approved', 'rejected')),
  reason text NOT NULL CHECK (length(btrim(reason)) > 0),
  approved_by text NOT NULL,
  approved_utc timestamptz NOT NULL);
CREATE INDEX approvals_session ON rollbench.approvals (session_pk, id);

-- Who and when are the server's, not the client's word.
CREATE FUNCTION rollbench.stamp_push() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  NEW.pushed_by := session_user;
  NEW.pushed_utc := now();
  RETURN NEW;
END $$;
CREATE TRIGGER stamp BEFORE INSERT ON rollbench.sessions
  FOR EACH ROW EXECUTE FUNCTION rollbench.stamp_push();
CREATE FUNCTION rollbench.stamp_approval() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  NEW.approved_by := session_user;
  NEW.approved_utc := now();
  RETURN NEW;
END $$;
CREATE TRIGGER stamp BEFORE INSERT ON rollbench.approvals
  FOR EACH ROW EXECUTE FUNCTION rollbench.stamp_approval();

-- Evidence is immutable for every role, the owner included.
CREATE FUNCTION rollbench.refuse_change() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  RAISE EXCEPTION 'rollbench archive: % on %.% refused: archived evidence is never changed or deleted',
    TG_OP, TG_TABLE_SCHEMA, TG_TABLE_NAME
    USING ERRCODE = 'RB001', HINT = 'QA adds an approval row instead';
END $$;

GRANT USAGE ON SCHEMA rollbench TO rollbench_operator, rollbench_qa;
GRANT SELECT ON rollbench.schema_version, rollbench.settings TO rollbench_operator, rollbench_qa;
-- Operators push sessions and read the index; QA reads everything and adds approvals.
GRANT SELECT, INSERT ON rollbench.sessions TO rollbench_operator;
GRANT INSERT ON rollbench.evidence, rollbench.runs, rollbench.analyses, rollbench.protocols,
  rollbench.audit TO rollbench_operator;
GRANT SELECT ON rollbench.approvals TO rollbench_operator;
GRANT USAGE ON SEQUENCE rollbench.sessions_id_seq TO rollbench_operator;
GRANT SELECT ON ALL TABLES IN SCHEMA rollbench TO rollbench_qa;
GRANT INSERT ON rollbench.approvals TO rollbench_qa;
GRANT USAGE ON SEQUENCE rollbench.approvals_id_seq TO rollbench_qa;
)SQL";
}

}  // namespace rb::archive
