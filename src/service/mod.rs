//! The HTTP API (axum): task specs in, trajectories and reports out.
//!
//! `app(state)` builds the router, so tests call it without a socket;
//! [`serve`] binds, logs requests and shuts down gracefully.

mod dto;
mod error;
mod openapi;
mod routes;

use std::net::SocketAddr;
use std::sync::Arc;
use std::time::Duration;

use axum::Router;
use tokio::sync::Semaphore;

pub use error::ApiError;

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
}

impl Default for ServiceConfig {
    fn default() -> Self {
        Self {
            max_concurrency: std::thread::available_parallelism().map_or(2, |n| n.get()),
            request_timeout: Duration::from_secs(30),
            queue_timeout: Duration::from_secs(5),
            body_limit: 1 << 20,
            limits: Limits::default(),
        }
    }
}

/// Shared state: configuration and the computation permits.
#[derive(Clone, Debug)]
pub struct AppState {
    config: Arc<ServiceConfig>,
    permits: Arc<Semaphore>,
}

impl AppState {
    /// State for a configuration.
    pub fn new(config: ServiceConfig) -> Self {
        let permits = Arc::new(Semaphore::new(config.max_concurrency.max(1)));
        Self {
            config: Arc::new(config),
            permits,
        }
    }
}

/// The router with every route, the body limit and the request log.
pub fn app(state: AppState) -> Router {
    routes::router(state)
}

/// Bind `addr`, serve until SIGINT/SIGTERM, then finish in-flight requests.
pub async fn serve(addr: SocketAddr, config: ServiceConfig) -> std::io::Result<()> {
    let listener = tokio::net::TcpListener::bind(addr).await?;
    tracing::info!(addr = %listener.local_addr()?, max_concurrency = config.max_concurrency, "nullpath serving");
    let router = app(AppState::new(config));
    axum::serve(listener, router)
        .with_graceful_shutdown(shutdown_signal())
        .await?;
    tracing::info!("nullpath stopped");
    Ok(())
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
