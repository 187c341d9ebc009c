//! Prometheus metrics (`GET /metrics`, text exposition format), through the
//! official `prometheus-client` crate: requests by route and status, latency
//! histograms by route, control steps computed, requests waiting for a
//! worker, busy and timeout rejections, and the request memory budget in use.

use std::sync::atomic::AtomicU64;
use std::sync::Arc;

use prometheus_client::encoding::EncodeLabelSet;
use prometheus_client::metrics::counter::Counter;
use prometheus_client::metrics::family::Family;
use prometheus_client::metrics::gauge::Gauge;
use prometheus_client::metrics::histogram::{exponential_buckets, Histogram};
use prometheus_client::registry::Registry;

/// Labels of a request: its route (the matched pattern, `unmatched` for
/// none) and method, and the status.
#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
pub(crate) struct RequestLabels {
    pub(crate) route: String,
    pub(crate) method: String,
    pub(crate) status: u16,
}

/// Labels of a latency: route and method.
#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
pub(crate) struct RouteLabels {
    pub(crate) route: String,
    pub(crate) method: String,
}

/// Why a request was turned away with a 503.
#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
pub(crate) struct RejectionLabels {
    /// `busy` (no worker or no memory budget in time) or `timeout`.
    pub(crate) reason: &'static str,
}

/// A failed store operation.
#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
pub(crate) struct StoreLabels {
    /// What was asked of the store: `robots`, `scenes`, `plans` or `ping`.
    pub(crate) op: &'static str,
}

/// Every metric of the service.
#[derive(Debug)]
pub(crate) struct Metrics {
    registry: Registry,
    pub(crate) requests: Family<RequestLabels, Counter>,
    pub(crate) latency: Family<RouteLabels, Histogram>,
    pub(crate) plan_steps: Counter,
    pub(crate) queue_depth: Gauge,
    pub(crate) rejections: Family<RejectionLabels, Counter>,
    pub(crate) budget_used_bytes: Gauge<u64, AtomicU64>,
    pub(crate) store_errors: Family<StoreLabels, Counter>,
}

impl Metrics {
    /// The metrics, registered.
    pub(crate) fn new(budget_bytes: u64) -> Arc<Self> {
        let mut registry = Registry::with_prefix("nullpath");
        let requests = Family::<RequestLabels, Counter>::default();
        registry.register(
            "http_requests",
            "HTTP requests by route, method and status",
            requests.clone(),
        );
        let latency = Family::<RouteLabels, Histogram>::new_with_constructor(|| {
            // 0.5 ms to about 33 s.
            Histogram::new(exponential_buckets(0.0005, 2.0, 17))
        });
        registry.register(
            "http_request_duration_seconds",
            "Latency of HTTP requests by route and method [s]",
            latency.clone(),
        );
        let plan_steps = Counter::default();
        registry.register(
            "plan_steps",
            "Control steps computed by plan and plot requests",
            plan_steps.clone(),
        );
        let queue_depth = Gauge::default();
        registry.register(
            "queue_depth",
            "Requests waiting for a worker",
            queue_depth.clone(),
        );
        let rejections = Family::<RejectionLabels, Counter>::default();
        // Both reasons shown from the start, at 0.
        for reason in ["busy", "timeout"] {
            let _ = rejections.get_or_create(&RejectionLabels { reason });
        }
        registry.register(
            "rejections",
            "Requests answered 503: busy (no worker or memory budget in time) or timeout",
            rejections.clone(),
        );
        let budget_used_bytes = Gauge::<u64, AtomicU64>::default();
        registry.register(
            "memory_budget_used_bytes",
            "Bytes of the request memory budget held by requests in flight",
            budget_used_bytes.clone(),
        );
        let budget_total = Gauge::<u64, AtomicU64>::default();
        budget_total.set(budget_bytes);
        registry.register(
            "memory_budget_bytes",
            "The request memory budget [bytes]",
            budget_total,
        );
        let store_errors = Family::<StoreLabels, Counter>::default();
        for op in ["robots", "scenes", "plans", "ping"] {
            let _ = store_errors.get_or_create(&StoreLabels { op });
        }
        registry.register(
            "store_errors",
            "Store operations that failed (database unreachable or failing), by kind",
            store_errors.clone(),
        );
        Arc::new(Self {
            registry,
            store_errors,
            requests,
            latency,
            plan_steps,
            queue_depth,
            rejections,
            budget_used_bytes,
        })
    }

    /// The text exposition of every metric.
    pub(crate) fn encode(&self) -> String {
        let mut text = String::new();
        // Writing into a String does not fail.
        let _ = prometheus_client::encoding::text::encode(&mut text, &self.registry);
        text
    }
}
