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
            message: shorten_numbers(&message.into()),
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

/// Longest run of digits a message keeps: a 300-digit number from a
/// request is not echoed back whole.
const MAX_DIGITS: usize = 20;

/// `message` with every run of more than [`MAX_DIGITS`] digits cut to its
/// first digits and a count (`1234567890123456789012345` ->
/// `1234567890...(25 digits)`), and at most 1000 characters in all.
fn shorten_numbers(message: &str) -> String {
    let mut out = String::with_capacity(message.len().min(1024));
    let mut digits = String::new();
    let flush = |digits: &mut String, out: &mut String| {
        if digits.len() > MAX_DIGITS {
            out.push_str(&digits[..10]);
            out.push_str(&format!("...({} digits)", digits.len()));
        } else {
            out.push_str(digits);
        }
        digits.clear();
    };
    for ch in message.chars() {
        if ch.is_ascii_digit() {
            digits.push(ch);
        } else {
            flush(&mut digits, &mut out);
            out.push(ch);
        }
    }
    flush(&mut digits, &mut out);
    if out.chars().count() > 1000 {
        out = out.chars().take(1000).collect::<String>() + "...";
    }
    out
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_numbers_are_not_echoed_in_messages() {
        let long = "9".repeat(300);
        let e = ApiError::invalid("x", format!("bad value {long} here"));
        assert_eq!(e.message, "bad value 9999999999...(300 digits) here");
        assert_eq!(ApiError::invalid("x", "step 12345").message, "step 12345");
        let e = ApiError::invalid("x", "a".repeat(5000));
        assert!(e.message.len() <= 1003);
    }
}
