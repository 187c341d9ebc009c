//! The one API error type: status, code, message and the offending field,
//! rendered as `{"error":{"code","message","field"}}`.

use axum::http::{header, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use crate::sim::SimError;
use crate::task::SpecError;

/// An error answered to a client.
#[derive(Debug, Clone, PartialEq)]
pub struct ApiError {
    /// HTTP status.
    pub status: StatusCode,
    /// Stable machine-readable code (`malformed_json`, `invalid_spec`, ...).
    pub code: &'static str,
    /// Human-readable message.
    pub message: String,
    /// Dotted path of the offending field, if any.
    pub field: Option<String>,
    /// Seconds for a Retry-After header (503 only).
    pub retry_after_s: Option<u64>,
}

#[derive(Serialize)]
struct Body<'a> {
    error: Inner<'a>,
}

#[derive(Serialize)]
struct Inner<'a> {
    code: &'a str,
    message: &'a str,
    field: Option<&'a str>,
}

impl ApiError {
    /// A new error without a field.
    pub fn new(status: StatusCode, code: &'static str, message: impl Into<String>) -> Self {
        Self {
            status,
            code,
            message: message.into(),
            field: None,
            retry_after_s: None,
        }
    }

    /// Attach the offending field.
    pub fn field(mut self, field: impl Into<String>) -> Self {
        let f = field.into();
        self.field = (!f.is_empty()).then_some(f);
        self
    }

    /// 400: the body is not JSON.
    pub fn malformed(message: impl Into<String>) -> Self {
        Self::new(StatusCode::BAD_REQUEST, "malformed_json", message)
    }

    /// 422: valid JSON that fails validation.
    pub fn invalid(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self::new(StatusCode::UNPROCESSABLE_ENTITY, "invalid_spec", message).field(field)
    }

    /// 404.
    pub fn not_found(message: impl Into<String>) -> Self {
        Self::new(StatusCode::NOT_FOUND, "not_found", message)
    }

    /// 503 with Retry-After.
    pub fn unavailable(code: &'static str, message: impl Into<String>, retry_after_s: u64) -> Self {
        let mut e = Self::new(StatusCode::SERVICE_UNAVAILABLE, code, message);
        e.retry_after_s = Some(retry_after_s);
        e
    }

    /// 500; the details are logged, not sent.
    pub fn internal() -> Self {
        Self::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal",
            "internal error; the request was logged",
        )
    }
}

impl From<SpecError> for ApiError {
    fn from(e: SpecError) -> Self {
        if e.is_syntax() {
            ApiError::malformed(e.message).field(e.field)
        } else if e.kind == crate::task::SpecErrorKind::NotFound {
            ApiError::new(StatusCode::NOT_FOUND, "unknown_robot", e.message).field(e.field)
        } else {
            ApiError::invalid(e.field, e.message)
        }
    }
}

impl From<SimError> for ApiError {
    fn from(e: SimError) -> Self {
        let code = match &e {
            SimError::IkFailed { .. } => "ik_failed",
            SimError::StartInCollision { .. } => "start_in_collision",
            SimError::JointLimit { .. } => "start_outside_limits",
            SimError::Controller { .. } => "singular",
            SimError::NonFinite { .. } => "non_finite",
            SimError::Cancelled { .. } => {
                return ApiError::unavailable(
                    "timeout",
                    "the computation exceeded the time limit",
                    5,
                );
            }
            #[allow(unreachable_patterns)]
            _ => "run_failed",
        };
        ApiError::new(StatusCode::UNPROCESSABLE_ENTITY, code, e.to_string()).field(e.field())
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let body = Body {
            error: Inner {
                code: self.code,
                message: &self.message,
                field: self.field.as_deref(),
            },
        };
        let mut resp = (self.status, axum::Json(body)).into_response();
        if let Some(s) = self.retry_after_s {
            resp.headers_mut()
                .insert(header::RETRY_AFTER, HeaderValue::from(s));
        }
        resp
    }
}
