//! The HTTP API (axum): task specs in, trajectories and reports out.
//!
//! `app(state)` builds the router, so tests call it without a socket;
//! [`serve`] binds, logs requests and shuts down gracefully.

mod budget;
mod dto;
mod error;
mod goal;
mod metrics;
mod moveit;
mod openapi;
mod plans;
mod robots;
mod routes;
mod scenes;
mod view;

use std::net::SocketAddr;
use std::sync::Arc;
use std::time::Duration;

use axum::Router;
use tokio::sync::Semaphore;

pub use error::{ApiError, ErrorCode};

use crate::task::Limits;

/// Service configuration.
#[derive(Clone, Debug)]
pub struct ServiceConfig {
    /// Concurrent computations (default: the number of cores).
    pub max_concurrency: usize,
    /// Time limit of one request, queueing included.
    pub request_timeout: Duration,
    /// Longest wait for a free worker before answering 503 busy.
    pub queue_timeout: Duration,
    /// Largest request body [bytes].
    pub body_limit: usize,
    /// Validation caps (steps, samples, obstacles).
    pub limits: Limits,
    /// Longest time to receive a request body (slow clients get 408).
    pub body_timeout: Duration,
    /// Longest time to receive a request's headers, and to wait for the
    /// next request on a kept-alive connection (then it is closed).
    pub header_timeout: Duration,
    /// Bearer token every `/v1` route requires (`None`: no authentication).
    pub token: Option<Token>,
    /// Longest time a client may take no bytes of a response before its
    /// connection is closed (a reader that stalled).
    pub write_timeout: Duration,
    /// Largest response body [bytes], as bounded at validation: a plan whose
    /// answer could be larger is refused (422 on `output.sample_dt`).
    pub max_response_bytes: u64,
    /// Memory budget [bytes] of all requests in flight together (their
    /// samples and responses, upper bounds reserved before a request waits
    /// for a worker, held until its body is sent or dropped); a request that
    /// finds it spent waits up to the queue timeout, then gets 503 busy.
    pub memory_budget_bytes: u64,
    /// The store's database: `sqlite://PATH?mode=rwc` or
    /// `postgres://user:password@host:port/db`; `None`: an in-memory SQLite
    /// database that lives as long as the process (the CLI's `serve` gives a
    /// file under `--data-dir` instead).
    pub database_url: Option<String>,
    /// Which stored plans are kept.
    pub retention: crate::store::Retention,
    /// The only directory obstacle `file`s are read from (`--scene-dir`;
    /// relative paths inside it, no `..`, no symbolic link out). `None`:
    /// a spec naming a file is a 422.
    pub scene_dir: Option<std::path::PathBuf>,
    /// Which named scenes are kept: a `PUT` past either limit is a 507.
    pub scene_retention: crate::store::SceneRetention,
    /// Most open client connections; one more is answered 503 and closed.
    pub max_connections: usize,
    /// Longest time in-flight requests may take to finish after SIGTERM or
    /// SIGINT; then the process ends, cancelling what still runs.
    pub drain_timeout: Duration,
}

impl ServiceConfig {
    /// Where requests' obstacle files may be read from.
    pub fn file_access(&self) -> crate::task::FileAccess {
        match &self.scene_dir {
            Some(dir) => crate::task::FileAccess::Sandbox(dir.clone()),
            None => crate::task::FileAccess::Denied,
        }
    }
}

/// A bearer token; its `Debug` does not show it.
#[derive(Clone, PartialEq, Eq)]
pub struct Token(String);

impl Token {
    /// A token from its text.
    pub fn new(token: impl Into<String>) -> Self {
        Self(token.into())
    }

    /// Constant-time comparison with a presented token (the time does not
    /// depend on where they differ).
    pub fn matches(&self, presented: &[u8]) -> bool {
        let expected = self.0.as_bytes();
        let mut diff = expected.len() ^ presented.len();
        for i in 0..expected.len().max(presented.len()) {
            let a = expected.get(i).copied().unwrap_or(0);
            let b = presented.get(i).copied().unwrap_or(0);
            diff |= usize::from(a ^ b);
        }
        std::hint::black_box(diff) == 0
    }
}

impl std::fmt::Debug for Token {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Token(<redacted>)")
    }
}

impl Default for ServiceConfig {
    fn default() -> Self {
        Self {
            max_concurrency: std::thread::available_parallelism().map_or(2, |n| n.get()),
            request_timeout: Duration::from_secs(30),
            queue_timeout: Duration::from_secs(5),
            body_limit: 1 << 20,
            limits: Limits::default(),
            body_timeout: Duration::from_secs(10),
            header_timeout: Duration::from_secs(10),
            token: None,
            write_timeout: Duration::from_secs(10),
            max_response_bytes: 128 << 20,
            memory_budget_bytes: 512 << 20,
            database_url: None,
            retention: crate::store::Retention::default(),
            scene_dir: None,
            scene_retention: crate::store::SceneRetention::default(),
            max_connections: 1024,
            drain_timeout: Duration::from_secs(10),
        }
    }
}

/// Shared state: configuration, the computation permits and the robot registry.
#[derive(Clone, Debug)]
pub struct AppState {
    config: Arc<ServiceConfig>,
    permits: Arc<Semaphore>,
    /// Registered robots (in memory) and the built-ins.
    registry: Arc<crate::robot::Registry>,
    budget: budget::ResponseBudget,
    metrics: Arc<metrics::Metrics>,
    /// Registered robots, named scenes and stored plans.
    store: Arc<crate::store::Store>,
}

impl AppState {
    /// State for a configuration (the database is connected lazily).
    ///
    /// # Errors
    /// The database URL is not one the store supports.
    pub fn try_new(config: ServiceConfig) -> Result<Self, crate::store::StoreError> {
        let store = match &config.database_url {
            Some(url) => crate::store::Store::open(url, config.retention)?,
            None => crate::store::Store::open("sqlite::memory:", config.retention)?,
        }
        .with_scene_retention(config.scene_retention);
        Ok(Self::with_store(config, store))
    }

    /// State for a configuration; a database URL the store does not support
    /// is replaced by an in-memory store (logged). Use [`AppState::try_new`]
    /// to refuse it instead.
    pub fn new(config: ServiceConfig) -> Self {
        let mut config = config;
        let store = match config
            .database_url
            .as_deref()
            .map(|u| crate::store::Store::open(u, config.retention))
        {
            Some(Ok(s)) => s,
            Some(Err(e)) => {
                tracing::error!(error = %e, "database URL refused; using an in-memory store");
                config.database_url = None;
                crate::store::Store::open("sqlite::memory:", config.retention)
                    .expect("the in-memory URL is valid")
            }
            None => crate::store::Store::open("sqlite::memory:", config.retention)
                .expect("the in-memory URL is valid"),
        };
        Self::with_store(config, store)
    }

    fn with_store(mut config: ServiceConfig, store: crate::store::Store) -> Self {
        // A planner allowed to search longer than a request may take would
        // be answered 503 before it could say "no solution in time".
        config.limits.max_planner_time_s = config
            .limits
            .max_planner_time_s
            .min(config.request_timeout.as_secs_f64());
        let store = store.with_scene_retention(config.scene_retention);
        let permits = Arc::new(Semaphore::new(config.max_concurrency.max(1)));
        let budget = budget::ResponseBudget::new(config.memory_budget_bytes);
        let metrics = metrics::Metrics::new(budget.total_bytes());
        Self {
            config: Arc::new(config),
            permits,
            registry: Arc::new(crate::robot::Registry::new()),
            budget,
            metrics,
            store: Arc::new(store),
        }
    }

    /// Count a failed store operation and log it; the 503 clients get.
    fn store_error(&self, op: &'static str, e: &crate::store::StoreError) -> ApiError {
        self.metrics
            .store_errors
            .get_or_create(&metrics::StoreLabels { op })
            .inc();
        match e {
            crate::store::StoreError::TooLarge { .. }
            | crate::store::StoreError::ScenesFull { .. } => ApiError::new(
                axum::http::StatusCode::INSUFFICIENT_STORAGE,
                ErrorCode::StoreFull,
                e.to_string(),
            ),
            _ => {
                tracing::error!(op, error = %e, "store operation failed");
                ApiError::unavailable(
                    ErrorCode::StoreUnavailable,
                    "the store (database) is unavailable; retry later",
                    5,
                )
            }
        }
    }
}

/// The router with every route, the body limit and the request log.
pub fn app(state: AppState) -> Router {
    routes::router(state)
}

/// Bind `addr`, serve until SIGINT/SIGTERM, then finish in-flight requests.
///
/// The accept loop is hyper's own rather than `axum::serve`, which offers no
/// header read timeout: a client that never finishes its headers (slow
/// loris) is disconnected after `header_timeout`.
pub async fn serve(addr: SocketAddr, config: ServiceConfig) -> std::io::Result<()> {
    let listener = tokio::net::TcpListener::bind(addr).await?;
    tracing::info!(addr = %listener.local_addr()?, max_concurrency = config.max_concurrency,
        auth = config.token.is_some(), "nullpath serving");
    let header_timeout = config.header_timeout;
    let write_timeout = config.write_timeout;
    let drain_timeout = config.drain_timeout;
    let connections = Arc::new(Semaphore::new(config.max_connections.max(1)));
    let state = AppState::try_new(config)
        .map_err(|e| std::io::Error::new(std::io::ErrorKind::InvalidInput, e.to_string()))?;
    match state.store.ping().await {
        Ok(()) => tracing::info!(backend = state.store.backend().name(), "store ready"),
        Err(e) => {
            tracing::warn!(error = %e, "store not reachable yet; the routes that need it answer 503 until it is")
        }
    }
    tracing::info!(
        memory_budget_mb = state.budget.total_bytes() / 1_000_000,
        "memory budget of the requests in flight"
    );
    let router = app(state.clone());
    let graceful = hyper_util::server::graceful::GracefulShutdown::new();
    let mut shutdown = std::pin::pin!(shutdown_signal());
    loop {
        let stream = tokio::select! {
            accepted = listener.accept() => match accepted {
                Ok((stream, _peer)) => stream,
                Err(e) => {
                    // Out of file descriptors and the like: back off, go on.
                    tracing::warn!(error = %e, "accept failed");
                    tokio::time::sleep(Duration::from_millis(50)).await;
                    continue;
                }
            },
            _ = &mut shutdown => break,
        };
        let Ok(slot) = connections.clone().try_acquire_owned() else {
            state.metrics.connections_refused.inc();
            tokio::spawn(refuse_connection(stream));
            continue;
        };
        let service = hyper_util::service::TowerToHyperService::new(router.clone());
        let conn = hyper::server::conn::http1::Builder::new()
            .timer(hyper_util::rt::TokioTimer::new())
            .header_read_timeout(header_timeout)
            .serve_connection(
                hyper_util::rt::TokioIo::new(budget::WriteTimeoutIo::new(stream, write_timeout)),
                service,
            );
        let conn = graceful.watch(conn);
        tokio::spawn(async move {
            let _slot = slot;
            if let Err(e) = conn.await {
                tracing::debug!(error = %e, "connection closed with an error");
            }
        });
    }
    drop(listener);
    if tokio::time::timeout(drain_timeout, graceful.shutdown())
        .await
        .is_err()
    {
        tracing::warn!(
            drain_timeout_s = drain_timeout.as_secs_f64(),
            "requests still in flight after the drain timeout: stopping anyway"
        );
    }
    tracing::info!("nullpath stopped");
    Ok(())
}

/// The answer to a connection over `max_connections`: a 503 written at
/// once (within 1 s), then the connection is closed.
async fn refuse_connection(mut stream: tokio::net::TcpStream) {
    use tokio::io::AsyncWriteExt;
    let body = r#"{"error":{"code":"busy","message":"too many open connections; retry later","field":null}}"#;
    let head = format!(
        "HTTP/1.1 503 Service Unavailable\r\ncontent-type: application/json\r\nretry-after: 1\r\nconnection: close\r\ncontent-length: {}\r\n\r\n",
        body.len()
    );
    let write = async {
        stream.write_all(head.as_bytes()).await?;
        stream.write_all(body.as_bytes()).await?;
        stream.shutdown().await
    };
    let _ = tokio::time::timeout(Duration::from_secs(1), write).await;
}

async fn shutdown_signal() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let term = async {
        if let Ok(mut s) = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate())
        {
            s.recv().await;
        }
    };
    #[cfg(not(unix))]
    let term = std::future::pending::<()>();
    tokio::select! {
        _ = ctrl_c => {},
        _ = term => {},
    }
    tracing::info!("shutdown signal received; finishing in-flight requests");
}
