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

/// Labels of a request: its route (the router's pattern, `unmatched` for
/// none), its method (one of [`METHODS`], else `other`) and the status:
/// every label comes from a fixed set, so the series are bounded.
#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
pub(crate) struct RequestLabels {
    pub(crate) route: String,
    pub(crate) method: &'static str,
    pub(crate) status: u16,
}

/// Labels of a latency: route and method.
#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
pub(crate) struct RouteLabels {
    pub(crate) route: String,
    pub(crate) method: &'static str,
}

/// The methods counted by name; any other is `other`.
pub(crate) const METHODS: [&str; 7] = ["GET", "POST", "PUT", "DELETE", "HEAD", "OPTIONS", "PATCH"];

/// A request method as a label: its name when in [`METHODS`], else `other`.
pub(crate) fn method_label(method: &axum::http::Method) -> &'static str {
    METHODS
        .iter()
        .find(|m| **m == method.as_str())
        .copied()
        .unwrap_or("other")
}

/// A status code as a label: itself when it is a valid HTTP status
/// (100-599, which hyper guarantees), else 0.
pub(crate) fn status_label(status: u16) -> u16 {
    if (100..600).contains(&status) {
        status
    } else {
        0
    }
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
    pub(crate) connections_refused: Counter,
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
        let connections_refused = Counter::default();
        registry.register(
            "connections_refused",
            "Connections answered 503 and closed because --max-connections were open",
            connections_refused.clone(),
        );
        Arc::new(Self {
            registry,
            connections_refused,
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn methods_outside_the_fixed_set_are_other() {
        use axum::http::Method;
        assert_eq!(method_label(&Method::GET), "GET");
        assert_eq!(method_label(&Method::PATCH), "PATCH");
        let odd = Method::from_bytes(&[b'X'; 8000]).unwrap();
        assert_eq!(method_label(&odd), "other");
        assert_eq!(method_label(&Method::from_bytes(b"get").unwrap()), "other");
        // 3,000 distinct methods make one series.
        let m = Metrics::new(1 << 20);
        for k in 0..3000 {
            let method = Method::from_bytes(format!("M{k:07}").as_bytes()).unwrap();
            m.requests
                .get_or_create(&RequestLabels {
                    route: "unmatched".into(),
                    method: method_label(&method),
                    status: 405,
                })
                .inc();
        }
        let text = m.encode();
        assert!(text.contains(r#"method="other""#), "{text}");
        assert!(text.len() < 10_000, "{} bytes", text.len());
    }
}
