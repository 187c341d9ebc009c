//! The store: registered robots, named scenes and stored plans that outlive
//! the process and are shared by replicas.
//!
//! One type over sqlx's `Any` driver, so SQLite (embedded, the default: a
//! file under the service's `--data-dir`) and PostgreSQL (`--database-url
//! postgres://...`, for several replicas) run the same code and the same
//! SQL. The schema is versioned by the migrations in `migrations/`, one
//! folder per backend with the same tables and columns (only the binary
//! column type differs), applied by sqlx's migrator on first use; a
//! database that is down when the service starts is migrated when it comes
//! back. Nothing here knows HTTP or JSON schemas: values are text and bytes.

use std::borrow::Cow;
use std::time::Duration;

use sqlx::any::AnyPoolOptions;
use sqlx::migrate::{Migration, MigrationType, Migrator};
use sqlx::AnyPool;
use sqlx::{Row, SqlSafeStr};

/// Errors of the store.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum StoreError {
    /// The database URL is not one the store supports.
    #[error("unsupported database URL (expected sqlite:... or postgres://...): {url}")]
    BadUrl {
        /// The URL, without its password.
        url: String,
    },
    /// The database cannot be reached or failed the operation.
    #[error("the store is unavailable: {message}")]
    Unavailable {
        /// What the driver said.
        message: String,
    },
    /// A stored value does not decode.
    #[error("stored {what} is corrupt")]
    Corrupt {
        /// Which value.
        what: &'static str,
    },
    /// A scene that would pass the scenes' retention limits.
    #[error("the store holds {held} {what} of scenes already, and this scene would pass its limit of {limit}; delete scenes first")]
    ScenesFull {
        /// `scenes` or `bytes`.
        what: &'static str,
        /// How many it holds now (other scenes than this one).
        held: u64,
        /// The limit.
        limit: u64,
    },
    /// A plan larger than the whole retention budget.
    #[error(
        "the plan takes {bytes} bytes stored, over the store's retention limit of {limit} bytes"
    )]
    TooLarge {
        /// Its stored size [bytes].
        bytes: u64,
        /// The retention limit [bytes].
        limit: u64,
    },
}

impl From<sqlx::Error> for StoreError {
    fn from(e: sqlx::Error) -> Self {
        match e {
            sqlx::Error::ColumnDecode { .. } | sqlx::Error::Decode(_) => {
                StoreError::Corrupt { what: "value" }
            }
            other => StoreError::Unavailable {
                message: other.to_string(),
            },
        }
    }
}

impl From<sqlx::migrate::MigrateError> for StoreError {
    fn from(e: sqlx::migrate::MigrateError) -> Self {
        StoreError::Unavailable {
            message: format!("migration failed: {e}"),
        }
    }
}

/// The database behind the store.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Backend {
    /// SQLite (a file, or in memory).
    Sqlite,
    /// PostgreSQL.
    Postgres,
}

impl Backend {
    /// The backend a URL names.
    pub fn of_url(url: &str) -> Option<Self> {
        if url.starts_with("sqlite:") {
            Some(Self::Sqlite)
        } else if url.starts_with("postgres://") || url.starts_with("postgresql://") {
            Some(Self::Postgres)
        } else {
            None
        }
    }

    /// Its name, as in metrics and logs.
    pub fn name(self) -> &'static str {
        match self {
            Self::Sqlite => "sqlite",
            Self::Postgres => "postgres",
        }
    }
}

/// Which stored plans are kept: the newest, within both limits; the oldest
/// go first when a new plan would pass one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Retention {
    /// Most plans kept.
    pub max_plans: u64,
    /// Most bytes of plans kept (their stored, compressed size) [bytes].
    pub max_bytes: u64,
}

impl Default for Retention {
    /// 1000 plans and 1 GiB.
    fn default() -> Self {
        Self {
            max_plans: 1000,
            max_bytes: 1 << 30,
        }
    }
}

/// The versioned schema of a backend (the files of `migrations/<backend>/`).
fn migrator(backend: Backend) -> Migrator {
    let sql: [(&'static str, &'static str); 2] = match backend {
        Backend::Sqlite => [
            (
                "init",
                include_str!("../../migrations/sqlite/0001_init.sql"),
            ),
            (
                "scene_summary",
                include_str!("../../migrations/sqlite/0002_scene_summary.sql"),
            ),
        ],
        Backend::Postgres => [
            (
                "init",
                include_str!("../../migrations/postgres/0001_init.sql"),
            ),
            (
                "scene_summary",
                include_str!("../../migrations/postgres/0002_scene_summary.sql"),
            ),
        ],
    };
    Migrator::with_migrations(
        sql.into_iter()
            .zip(1..)
            .map(|((name, sql), version)| {
                Migration::new(
                    version,
                    Cow::Borrowed(name),
                    MigrationType::Simple,
                    sql.into_sql_str(),
                    false,
                )
            })
            .collect(),
    )
}

/// A URL with its password replaced by `***` (for messages and logs).
pub fn redact_url(url: &str) -> String {
    match (url.find("://"), url.rfind('@')) {
        (Some(s), Some(at)) if at > s => {
            let userinfo = &url[s + 3..at];
            match userinfo.split_once(':') {
                Some((user, _)) => format!("{}{user}:***{}", &url[..s + 3], &url[at..]),
                None => url.to_string(),
            }
        }
        _ => url.to_string(),
    }
}

/// A plan to store: its spec and answers (the binary ones zstd-compressed).
#[derive(Clone, Debug, Default)]
pub struct NewPlan {
    /// The task's name.
    pub name: String,
    /// The robot's name or id.
    pub robot: String,
    /// The task spec JSON.
    pub spec: String,
    /// The report JSON.
    pub report: String,
    /// zstd of the JSON answer (samples and report).
    pub result: Vec<u8>,
    /// zstd of the CSV answer.
    pub csv: Vec<u8>,
    /// zstd of the viewer's answer (samples with geometry).
    pub view: Vec<u8>,
    /// Number of samples.
    pub samples: u64,
}

impl NewPlan {
    /// Bytes it takes stored (what retention counts).
    pub fn stored_bytes(&self) -> u64 {
        (self.spec.len() + self.report.len() + self.result.len() + self.csv.len() + self.view.len())
            as u64
    }
}

/// A stored plan's description (without its samples).
#[derive(Clone, Debug, PartialEq)]
pub struct PlanMeta {
    /// Its id (UUID v7).
    pub id: String,
    /// When it was stored [ms since the Unix epoch].
    pub created_ms: i64,
    /// The task's name.
    pub name: String,
    /// The robot's name or id.
    pub robot: String,
    /// Number of samples.
    pub samples: u64,
    /// Bytes it takes stored.
    pub stored_bytes: u64,
    /// The report JSON.
    pub report: String,
    /// The task spec JSON.
    pub spec: String,
}

/// One of a stored plan's answers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlanBlob {
    /// The JSON answer (samples and report).
    Result,
    /// The CSV answer.
    Csv,
    /// Samples with geometry (for the viewer).
    View,
}

/// Which named scenes are kept: at most `max_scenes`, of at most
/// `max_bytes` in all (their JSON). Unlike plans, scenes are never dropped
/// to make room: a `PUT` past a limit is refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SceneRetention {
    /// Most scenes.
    pub max_scenes: u64,
    /// Most bytes of scene JSON in all [bytes].
    pub max_bytes: u64,
}

impl Default for SceneRetention {
    /// 256 scenes and 256 MiB.
    fn default() -> Self {
        Self {
            max_scenes: 256,
            max_bytes: 256 << 20,
        }
    }
}

/// A named scene in a listing: its name, summary JSON (`None` for scenes
/// stored before summaries were) and time.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneListing {
    /// Its name.
    pub name: String,
    /// The summary written with it.
    pub summary: Option<String>,
    /// When it was last written [ms since the Unix epoch].
    pub updated_ms: i64,
}

/// A named scene's row.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneRow {
    /// Its name.
    pub name: String,
    /// The scene JSON.
    pub spec: String,
    /// When it was last written [ms since the Unix epoch].
    pub updated_ms: i64,
}

/// Milliseconds since the Unix epoch.
fn now_ms() -> i64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_millis() as i64)
}

fn to_u64(v: i64) -> u64 {
    u64::try_from(v).unwrap_or(0)
}

/// The store: a connection pool and the state of its migrations.
#[derive(Debug)]
pub struct Store {
    pool: AnyPool,
    backend: Backend,
    retention: Retention,
    scene_retention: SceneRetention,
    migrated: tokio::sync::OnceCell<()>,
}

impl Store {
    /// A store on `url` (`sqlite://PATH?mode=rwc`, `sqlite::memory:` or
    /// `postgres://user:password@host:port/db`). Connects lazily: a database
    /// that is down now is no error here (operations report it).
    pub fn open(url: &str, retention: Retention) -> Result<Self, StoreError> {
        sqlx::any::install_default_drivers();
        let backend = Backend::of_url(url).ok_or_else(|| StoreError::BadUrl {
            url: redact_url(url),
        })?;
        let memory = url.contains(":memory:") || url.contains("mode=memory");
        let mut options = AnyPoolOptions::new()
            .acquire_timeout(Duration::from_secs(2))
            .max_connections(match backend {
                Backend::Sqlite => 4,
                Backend::Postgres => 8,
            });
        if memory {
            // One connection that never closes: an in-memory database lives
            // as long as its connection.
            options = options
                .max_connections(1)
                .min_connections(1)
                .idle_timeout(None)
                .max_lifetime(None);
        }
        let pool = options
            .connect_lazy(url)
            .map_err(|e| StoreError::Unavailable {
                message: format!("{} ({})", e, redact_url(url)),
            })?;
        Ok(Self {
            pool,
            backend,
            retention,
            scene_retention: SceneRetention::default(),
            migrated: tokio::sync::OnceCell::new(),
        })
    }

    /// This store, keeping scenes within `limits`.
    pub fn with_scene_retention(mut self, limits: SceneRetention) -> Self {
        self.scene_retention = limits;
        self
    }

    /// An empty in-memory SQLite store (tests, and services run without a
    /// data directory).
    pub fn memory() -> Self {
        Self::open("sqlite::memory:", Retention::default()).expect("a valid URL")
    }

    /// The backend.
    pub fn backend(&self) -> Backend {
        self.backend
    }

    /// The retention limits.
    pub fn retention(&self) -> Retention {
        self.retention
    }

    /// Apply the migrations once (retried on the next call after a failure).
    async fn ready(&self) -> Result<&AnyPool, StoreError> {
        self.migrated
            .get_or_try_init(|| async {
                migrator(self.backend).run(&self.pool).await?;
                tracing::info!(backend = self.backend.name(), "store migrated");
                Ok::<(), StoreError>(())
            })
            .await?;
        Ok(&self.pool)
    }

    /// Reachable and migrated.
    pub async fn ping(&self) -> Result<(), StoreError> {
        let pool = self.ready().await?;
        sqlx::query("SELECT 1").execute(pool).await?;
        Ok(())
    }

    // ---- robots -------------------------------------------------------

    /// Store a registration body by its content id (no-op when present).
    pub async fn put_robot(&self, id: &str, spec: &str) -> Result<(), StoreError> {
        let pool = self.ready().await?;
        sqlx::query(
            "INSERT INTO robots (id, spec, created_ms) VALUES ($1, $2, $3) ON CONFLICT (id) DO NOTHING",
        )
        .bind(id)
        .bind(spec)
        .bind(now_ms())
        .execute(pool)
        .await?;
        Ok(())
    }

    /// A registration body by id.
    pub async fn get_robot(&self, id: &str) -> Result<Option<String>, StoreError> {
        let pool = self.ready().await?;
        let row = sqlx::query("SELECT spec FROM robots WHERE id = $1")
            .bind(id)
            .fetch_optional(pool)
            .await?;
        Ok(match row {
            Some(r) => Some(r.try_get::<String, _>(0)?),
            None => None,
        })
    }

    /// Every registered robot's id, oldest first.
    pub async fn robot_ids(&self) -> Result<Vec<String>, StoreError> {
        let pool = self.ready().await?;
        let rows = sqlx::query("SELECT id FROM robots ORDER BY created_ms, id")
            .fetch_all(pool)
            .await?;
        rows.iter()
            .map(|r| r.try_get::<String, _>(0).map_err(StoreError::from))
            .collect()
    }

    /// Forget a robot; false when it was not there.
    pub async fn delete_robot(&self, id: &str) -> Result<bool, StoreError> {
        let pool = self.ready().await?;
        let done = sqlx::query("DELETE FROM robots WHERE id = $1")
            .bind(id)
            .execute(pool)
            .await?;
        Ok(done.rows_affected() > 0)
    }

    // ---- scenes -------------------------------------------------------

    /// Create or replace a scene with its listing `summary`; true when it
    /// was created. Refused ([`StoreError::ScenesFull`]) when the scenes
    /// would pass their retention limits (checked against the other
    /// scenes; replicas writing at once may pass them by their writes).
    pub async fn put_scene(
        &self,
        name: &str,
        spec: &str,
        summary: &str,
    ) -> Result<bool, StoreError> {
        let pool = self.ready().await?;
        let existed = sqlx::query("SELECT 1 FROM scenes WHERE name = $1")
            .bind(name)
            .fetch_optional(pool)
            .await?
            .is_some();
        let others = sqlx::query(
            "SELECT COUNT(*), COALESCE(SUM(LENGTH(spec)), 0) FROM scenes WHERE name <> $1",
        )
        .bind(name)
        .fetch_one(pool)
        .await?;
        let count = to_u64(others.try_get::<i64, _>(0)?);
        let bytes = to_u64(others.try_get::<i64, _>(1)?);
        let limits = self.scene_retention;
        if count + 1 > limits.max_scenes {
            return Err(StoreError::ScenesFull {
                what: "scenes",
                held: count,
                limit: limits.max_scenes,
            });
        }
        if bytes + spec.len() as u64 > limits.max_bytes {
            return Err(StoreError::ScenesFull {
                what: "bytes",
                held: bytes,
                limit: limits.max_bytes,
            });
        }
        sqlx::query(
            "INSERT INTO scenes (name, spec, updated_ms, summary) VALUES ($1, $2, $3, $4) \
             ON CONFLICT (name) DO UPDATE SET spec = excluded.spec, \
             updated_ms = excluded.updated_ms, summary = excluded.summary",
        )
        .bind(name)
        .bind(spec)
        .bind(now_ms())
        .bind(summary)
        .execute(pool)
        .await?;
        Ok(!existed)
    }

    /// A scene by name.
    pub async fn get_scene(&self, name: &str) -> Result<Option<SceneRow>, StoreError> {
        let pool = self.ready().await?;
        let row = sqlx::query("SELECT name, spec, updated_ms FROM scenes WHERE name = $1")
            .bind(name)
            .fetch_optional(pool)
            .await?;
        row.map(|r| scene_row(&r)).transpose()
    }

    /// Scenes by name: at most `limit` after `cursor` (the last name of
    /// the previous page), and the cursor of the next page. Reads the
    /// summaries, not the scenes.
    pub async fn list_scenes(
        &self,
        limit: u32,
        cursor: Option<&str>,
    ) -> Result<(Vec<SceneListing>, Option<String>), StoreError> {
        let pool = self.ready().await?;
        let take = i64::from(limit) + 1;
        let rows = sqlx::query(
            "SELECT name, summary, updated_ms FROM scenes WHERE name > $1 ORDER BY name LIMIT $2",
        )
        .bind(cursor.unwrap_or(""))
        .bind(take)
        .fetch_all(pool)
        .await?;
        let mut scenes = rows
            .iter()
            .map(|r| {
                Ok(SceneListing {
                    name: r.try_get(0)?,
                    summary: r.try_get(1)?,
                    updated_ms: r.try_get(2)?,
                })
            })
            .collect::<Result<Vec<_>, StoreError>>()?;
        let next = if scenes.len() > limit as usize {
            scenes.truncate(limit as usize);
            scenes.last().map(|s| s.name.clone())
        } else {
            None
        };
        Ok((scenes, next))
    }

    /// Delete a scene; false when it was not there.
    pub async fn delete_scene(&self, name: &str) -> Result<bool, StoreError> {
        let pool = self.ready().await?;
        let done = sqlx::query("DELETE FROM scenes WHERE name = $1")
            .bind(name)
            .execute(pool)
            .await?;
        Ok(done.rows_affected() > 0)
    }

    // ---- plans --------------------------------------------------------

    /// Store a plan under a new id, then drop the oldest plans past the
    /// retention limits. Returns its description.
    pub async fn put_plan(&self, plan: NewPlan) -> Result<PlanMeta, StoreError> {
        let bytes = plan.stored_bytes();
        if bytes > self.retention.max_bytes {
            return Err(StoreError::TooLarge {
                bytes,
                limit: self.retention.max_bytes,
            });
        }
        let pool = self.ready().await?;
        let id = uuid::Uuid::now_v7().to_string();
        let created_ms = now_ms();
        sqlx::query(
            "INSERT INTO plans (id, created_ms, name, robot, spec, report, result, csv, view, samples, stored_bytes) \
             VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11)",
        )
        .bind(&id)
        .bind(created_ms)
        .bind(&plan.name)
        .bind(&plan.robot)
        .bind(&plan.spec)
        .bind(&plan.report)
        .bind(&plan.result)
        .bind(&plan.csv)
        .bind(&plan.view)
        .bind(plan.samples as i64)
        .bind(bytes as i64)
        .execute(pool)
        .await?;
        let dropped = self.enforce_retention(&id).await?;
        if dropped > 0 {
            tracing::info!(dropped, "retention: oldest stored plans deleted");
        }
        Ok(PlanMeta {
            id,
            created_ms,
            name: plan.name,
            robot: plan.robot,
            samples: plan.samples,
            stored_bytes: bytes,
            report: plan.report,
            spec: plan.spec,
        })
    }

    /// Delete the oldest plans (never `keep`) until both limits hold;
    /// returns how many went.
    async fn enforce_retention(&self, keep: &str) -> Result<u64, StoreError> {
        let pool = self.ready().await?;
        let row = sqlx::query(
            "SELECT COUNT(*), CAST(COALESCE(SUM(stored_bytes), 0) AS BIGINT) FROM plans",
        )
        .fetch_one(pool)
        .await?;
        let (mut count, mut bytes) = (
            to_u64(row.try_get::<i64, _>(0)?),
            to_u64(row.try_get::<i64, _>(1)?),
        );
        if count <= self.retention.max_plans && bytes <= self.retention.max_bytes {
            return Ok(0);
        }
        let rows = sqlx::query("SELECT id, stored_bytes FROM plans ORDER BY id")
            .fetch_all(pool)
            .await?;
        let mut dropped = 0;
        for r in &rows {
            if count <= self.retention.max_plans && bytes <= self.retention.max_bytes {
                break;
            }
            let id: String = r.try_get(0)?;
            if id == keep {
                continue;
            }
            let size = to_u64(r.try_get::<i64, _>(1)?);
            if self.delete_plan(&id).await? {
                dropped += 1;
                count = count.saturating_sub(1);
                bytes = bytes.saturating_sub(size);
            }
        }
        Ok(dropped)
    }

    /// A stored plan's description.
    pub async fn get_plan(&self, id: &str) -> Result<Option<PlanMeta>, StoreError> {
        let pool = self.ready().await?;
        let row = sqlx::query(
            "SELECT id, created_ms, name, robot, samples, stored_bytes, report, spec FROM plans WHERE id = $1",
        )
        .bind(id)
        .fetch_optional(pool)
        .await?;
        row.map(|r| plan_meta(&r, true)).transpose()
    }

    /// One of a stored plan's answers (zstd-compressed).
    pub async fn get_plan_blob(
        &self,
        id: &str,
        blob: PlanBlob,
    ) -> Result<Option<Vec<u8>>, StoreError> {
        let pool = self.ready().await?;
        let sql = match blob {
            PlanBlob::Result => "SELECT result FROM plans WHERE id = $1",
            PlanBlob::Csv => "SELECT csv FROM plans WHERE id = $1",
            PlanBlob::View => "SELECT view FROM plans WHERE id = $1",
        };
        let row = sqlx::query(sql).bind(id).fetch_optional(pool).await?;
        Ok(match row {
            Some(r) => Some(r.try_get::<Vec<u8>, _>(0)?),
            None => None,
        })
    }

    /// Stored plans, newest first: at most `limit` after `cursor` (the last
    /// id of the previous page), and the cursor of the next page.
    pub async fn list_plans(
        &self,
        limit: u32,
        cursor: Option<&str>,
    ) -> Result<(Vec<PlanMeta>, Option<String>), StoreError> {
        let pool = self.ready().await?;
        let take = i64::from(limit) + 1;
        let rows =
            match cursor {
                Some(c) => sqlx::query(
                    "SELECT id, created_ms, name, robot, samples, stored_bytes, report FROM plans \
                     WHERE id < $1 ORDER BY id DESC LIMIT $2",
                )
                .bind(c)
                .bind(take)
                .fetch_all(pool)
                .await?,
                None => sqlx::query(
                    "SELECT id, created_ms, name, robot, samples, stored_bytes, report FROM plans \
                     ORDER BY id DESC LIMIT $1",
                )
                .bind(take)
                .fetch_all(pool)
                .await?,
            };
        let mut plans = rows
            .iter()
            .map(|r| plan_meta(r, false))
            .collect::<Result<Vec<_>, _>>()?;
        let next = if plans.len() > limit as usize {
            plans.truncate(limit as usize);
            plans.last().map(|p| p.id.clone())
        } else {
            None
        };
        Ok((plans, next))
    }

    /// Delete a stored plan; false when it was not there.
    pub async fn delete_plan(&self, id: &str) -> Result<bool, StoreError> {
        let pool = self.ready().await?;
        let done = sqlx::query("DELETE FROM plans WHERE id = $1")
            .bind(id)
            .execute(pool)
            .await?;
        Ok(done.rows_affected() > 0)
    }
}

fn scene_row(r: &sqlx::any::AnyRow) -> Result<SceneRow, StoreError> {
    Ok(SceneRow {
        name: r.try_get(0)?,
        spec: r.try_get(1)?,
        updated_ms: r.try_get(2)?,
    })
}

fn plan_meta(r: &sqlx::any::AnyRow, with_spec: bool) -> Result<PlanMeta, StoreError> {
    Ok(PlanMeta {
        id: r.try_get(0)?,
        created_ms: r.try_get(1)?,
        name: r.try_get(2)?,
        robot: r.try_get(3)?,
        samples: to_u64(r.try_get::<i64, _>(4)?),
        stored_bytes: to_u64(r.try_get::<i64, _>(5)?),
        report: r.try_get(6)?,
        spec: if with_spec {
            r.try_get(7)?
        } else {
            String::new()
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plan(name: &str, payload: usize) -> NewPlan {
        NewPlan {
            name: name.into(),
            robot: "xarm7".into(),
            spec: "{}".into(),
            report: format!("{{\"name\":\"{name}\"}}"),
            result: vec![1; payload],
            csv: vec![2; 3],
            view: vec![3; 4],
            samples: 5,
        }
    }

    #[tokio::test]
    async fn plans_round_trip_list_newest_first_and_page_by_cursor() {
        let store = Store::memory();
        let mut ids = Vec::new();
        for i in 0..5 {
            ids.push(store.put_plan(plan(&format!("p{i}"), 10)).await.unwrap().id);
        }
        let got = store.get_plan(&ids[2]).await.unwrap().unwrap();
        assert_eq!(got.name, "p2");
        assert_eq!(got.samples, 5);
        assert_eq!(got.stored_bytes, plan("p2", 10).stored_bytes());
        assert_eq!(
            store
                .get_plan_blob(&ids[2], PlanBlob::Result)
                .await
                .unwrap()
                .unwrap(),
            vec![1; 10]
        );
        assert_eq!(
            store
                .get_plan_blob(&ids[2], PlanBlob::View)
                .await
                .unwrap()
                .unwrap(),
            vec![3; 4]
        );
        let (page, next) = store.list_plans(2, None).await.unwrap();
        assert_eq!(
            page.iter().map(|p| p.name.as_str()).collect::<Vec<_>>(),
            ["p4", "p3"]
        );
        let (page, next) = store.list_plans(2, next.as_deref()).await.unwrap();
        assert_eq!(
            page.iter().map(|p| p.name.as_str()).collect::<Vec<_>>(),
            ["p2", "p1"]
        );
        let (page, next) = store.list_plans(2, next.as_deref()).await.unwrap();
        assert_eq!(page.len(), 1);
        assert_eq!(next, None);
        assert!(store.delete_plan(&ids[0]).await.unwrap());
        assert!(!store.delete_plan(&ids[0]).await.unwrap());
        assert!(store.get_plan(&ids[0]).await.unwrap().is_none());
    }

    #[tokio::test]
    async fn retention_drops_the_oldest_by_count_and_by_bytes() {
        let one = plan("x", 100).stored_bytes();
        let store = Store::open(
            "sqlite::memory:",
            Retention {
                max_plans: 3,
                max_bytes: 10 * one,
            },
        )
        .unwrap();
        let mut ids = Vec::new();
        for i in 0..5 {
            ids.push(
                store
                    .put_plan(plan(&format!("p{i}"), 100))
                    .await
                    .unwrap()
                    .id,
            );
        }
        let (page, _) = store.list_plans(10, None).await.unwrap();
        assert_eq!(
            page.iter().map(|p| p.name.as_str()).collect::<Vec<_>>(),
            ["p4", "p3", "p2"],
            "count limit: the two oldest went"
        );
        // A plan of about 7 units of bytes leaves room for 2 of 1 unit
        // (names and reports make each a few bytes over a unit).
        let big = plan("big", 100 + 6 * one as usize);
        store.put_plan(big).await.unwrap();
        let (page, _) = store.list_plans(10, None).await.unwrap();
        assert_eq!(
            page.iter().map(|p| p.name.as_str()).collect::<Vec<_>>(),
            ["big", "p4", "p3"]
        );
        let total: u64 = page.iter().map(|p| p.stored_bytes).sum();
        assert!(total <= 10 * one, "{total} > {}", 10 * one);
        let err = store.put_plan(plan("huge", 20 * one as usize)).await;
        assert!(matches!(err, Err(StoreError::TooLarge { .. })), "{err:?}");
    }

    #[tokio::test]
    async fn scenes_are_paged_by_name_and_kept_within_their_limits() {
        let store = Store::memory().with_scene_retention(SceneRetention {
            max_scenes: 3,
            max_bytes: 100,
        });
        for name in ["c", "a", "b"] {
            assert!(store
                .put_scene(name, "{}", "{\"obstacles\":0}")
                .await
                .unwrap());
        }
        // A fourth scene passes the count; replacing one does not.
        let e = store.put_scene("d", "{}", "{}").await.unwrap_err();
        assert!(
            matches!(
                e,
                StoreError::ScenesFull {
                    what: "scenes",
                    held: 3,
                    limit: 3
                }
            ),
            "{e}"
        );
        assert!(!store.put_scene("a", "{}", "{}").await.unwrap());
        // Bytes: 2 + 2 held by the others, 97 more pass 100.
        let big = format!("\"{}\"", "x".repeat(95));
        let e = store.put_scene("a", &big, "{}").await.unwrap_err();
        assert!(
            matches!(
                e,
                StoreError::ScenesFull {
                    what: "bytes",
                    held: 4,
                    limit: 100
                }
            ),
            "{e}"
        );
        let (page, next) = store.list_scenes(2, None).await.unwrap();
        let names: Vec<&str> = page.iter().map(|s| s.name.as_str()).collect();
        assert_eq!((names, next.as_deref()), (vec!["a", "b"], Some("b")));
        assert_eq!(page[1].summary.as_deref(), Some("{\"obstacles\":0}"));
        let (page, next) = store.list_scenes(2, Some("b")).await.unwrap();
        assert_eq!((page.len(), page[0].name.as_str(), next), (1, "c", None));
    }

    #[tokio::test]
    async fn robots_and_scenes_round_trip() {
        let store = Store::memory();
        store.put_robot("r1", "{\"urdf\":1}").await.unwrap();
        store.put_robot("r1", "{\"urdf\":1}").await.unwrap();
        assert_eq!(store.robot_ids().await.unwrap(), ["r1"]);
        assert_eq!(
            store.get_robot("r1").await.unwrap().as_deref(),
            Some("{\"urdf\":1}")
        );
        assert!(store.delete_robot("r1").await.unwrap());
        assert!(store.get_robot("r1").await.unwrap().is_none());

        assert!(store.put_scene("cell", "{\"a\":1}", "{}").await.unwrap());
        assert!(!store.put_scene("cell", "{\"a\":2}", "{}").await.unwrap());
        assert_eq!(
            store.get_scene("cell").await.unwrap().unwrap().spec,
            "{\"a\":2}"
        );
        assert_eq!(store.list_scenes(10, None).await.unwrap().0.len(), 1);
        assert!(store.delete_scene("cell").await.unwrap());
        assert!(!store.delete_scene("cell").await.unwrap());
    }

    #[tokio::test]
    async fn a_file_store_keeps_its_plans_across_reopening() {
        let dir = tempfile::tempdir().unwrap();
        let url = format!("sqlite://{}/n.db?mode=rwc", dir.path().display());
        let id = {
            let store = Store::open(&url, Retention::default()).unwrap();
            store.put_plan(plan("kept", 10)).await.unwrap().id
        };
        let store = Store::open(&url, Retention::default()).unwrap();
        assert_eq!(store.get_plan(&id).await.unwrap().unwrap().name, "kept");
    }

    #[tokio::test]
    async fn a_database_that_is_down_is_unavailable_not_a_panic() {
        // Port 9 on loopback: nothing listens there.
        let store =
            Store::open("postgres://u:secret@127.0.0.1:9/db", Retention::default()).unwrap();
        let err = store.ping().await.unwrap_err();
        assert!(matches!(err, StoreError::Unavailable { .. }), "{err:?}");
        assert!(!err.to_string().contains("secret"));
    }

    #[test]
    fn urls_are_checked_and_redacted() {
        assert!(matches!(
            Store::open("mysql://x", Retention::default()),
            Err(StoreError::BadUrl { .. })
        ));
        assert_eq!(
            redact_url("postgres://me:pw@h:5432/db"),
            "postgres://me:***@h:5432/db"
        );
        assert_eq!(redact_url("sqlite://a/b.db"), "sqlite://a/b.db");
    }

    #[test]
    fn both_backends_define_the_same_tables_and_columns() {
        let cols = |sql: &str| -> Vec<String> {
            sql.lines()
                .map(str::trim)
                .filter(|l| !l.starts_with("--") && !l.is_empty())
                .map(|l| l.split_whitespace().next().unwrap_or("").to_string())
                .collect()
        };
        let lite = include_str!("../../migrations/sqlite/0001_init.sql");
        let pg = include_str!("../../migrations/postgres/0001_init.sql");
        assert_eq!(cols(lite), cols(pg));
        assert!(cols(lite).contains(&"stored_bytes".to_string()));
    }
}
