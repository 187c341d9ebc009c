//! The one API error type: status, code, message and the offending field,
//! rendered as `{"error":{"code","message","field"}}`.

use axum::http::{header, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use crate::sim::SimError;
use crate::task::SpecError;

/// Every error code the service answers, with its HTTP status.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum ErrorCode {
    /// 400: the body is not JSON (or not UTF-8, or not gzip/zstd as declared).
    MalformedJson,
    /// 422: valid JSON that fails validation (`field` names it).
    InvalidSpec,
    /// 400: a path parameter that is not valid (not UTF-8, not a UUID, a bad name).
    InvalidPath,
    /// 400: a query parameter that is not valid.
    InvalidQuery,
    /// 413: the body is over the size limit.
    PayloadTooLarge,
    /// 415: not `application/json`, or a `Content-Encoding` not decoded.
    UnsupportedMediaType,
    /// 404: no such route or figure.
    NotFound,
    /// 404: a robot name or id that resolves to nothing.
    UnknownRobot,
    /// 404: no scene of that name.
    UnknownScene,
    /// 404: no stored plan of that id.
    UnknownPlan,
    /// 405.
    MethodNotAllowed,
    /// 401: missing or wrong bearer token.
    Unauthorized,
    /// 408: the body did not arrive in time.
    BodyTimeout,
    /// 409: a built-in robot cannot be deleted.
    BuiltinRobot,
    /// 507: the robot registry is full.
    RegistryFull,
    /// 507: a plan larger than the store's retention limit.
    StoreFull,
    /// 503: no worker or memory budget free in time (Retry-After).
    Busy,
    /// 503: over the time limit (Retry-After).
    Timeout,
    /// 503: the store (database) is unreachable (Retry-After).
    StoreUnavailable,
    /// 422: the start configuration is in collision.
    StartInCollision,
    /// 422: the start IK did not converge.
    IkFailed,
    /// 422: the start is outside the joint limits.
    StartOutsideLimits,
    /// 422: the controller met a singularity it cannot pass.
    Singular,
    /// 422: the run produced a non-finite value.
    NonFinite,
    /// 422: the run failed otherwise.
    RunFailed,
    /// 500: an internal error (logged, never detailed to clients).
    Internal,
}

impl ErrorCode {
    /// Every code.
    pub const ALL: [ErrorCode; 26] = [
        Self::MalformedJson,
        Self::InvalidSpec,
        Self::InvalidPath,
        Self::InvalidQuery,
        Self::PayloadTooLarge,
        Self::UnsupportedMediaType,
        Self::NotFound,
        Self::UnknownRobot,
        Self::UnknownScene,
        Self::UnknownPlan,
        Self::MethodNotAllowed,
        Self::Unauthorized,
        Self::BodyTimeout,
        Self::BuiltinRobot,
        Self::RegistryFull,
        Self::StoreFull,
        Self::Busy,
        Self::Timeout,
        Self::StoreUnavailable,
        Self::StartInCollision,
        Self::IkFailed,
        Self::StartOutsideLimits,
        Self::Singular,
        Self::NonFinite,
        Self::RunFailed,
        Self::Internal,
    ];

    /// The code as it is sent (`snake_case`).
    pub fn as_str(self) -> &'static str {
        match self {
            Self::MalformedJson => "malformed_json",
            Self::InvalidSpec => "invalid_spec",
            Self::InvalidPath => "invalid_path",
            Self::InvalidQuery => "invalid_query",
            Self::PayloadTooLarge => "payload_too_large",
            Self::UnsupportedMediaType => "unsupported_media_type",
            Self::NotFound => "not_found",
            Self::UnknownRobot => "unknown_robot",
            Self::UnknownScene => "unknown_scene",
            Self::UnknownPlan => "unknown_plan",
            Self::MethodNotAllowed => "method_not_allowed",
            Self::Unauthorized => "unauthorized",
            Self::BodyTimeout => "body_timeout",
            Self::BuiltinRobot => "builtin_robot",
            Self::RegistryFull => "registry_full",
            Self::StoreFull => "store_full",
            Self::Busy => "busy",
            Self::Timeout => "timeout",
            Self::StoreUnavailable => "store_unavailable",
            Self::StartInCollision => "start_in_collision",
            Self::IkFailed => "ik_failed",
            Self::StartOutsideLimits => "start_outside_limits",
            Self::Singular => "singular",
            Self::NonFinite => "non_finite",
            Self::RunFailed => "run_failed",
            Self::Internal => "internal",
        }
    }
}

impl std::fmt::Display for ErrorCode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl PartialEq<&str> for ErrorCode {
    fn eq(&self, other: &&str) -> bool {
        self.as_str() == *other
    }
}

/// An error answered to a client.
#[derive(Debug, Clone, PartialEq)]
pub struct ApiError {
    /// HTTP status.
    pub status: StatusCode,
    /// Stable machine-readable code.
    pub code: ErrorCode,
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
    pub fn new(status: StatusCode, code: ErrorCode, message: impl Into<String>) -> Self {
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
        Self::new(StatusCode::BAD_REQUEST, ErrorCode::MalformedJson, message)
    }

    /// 422: valid JSON that fails validation.
    pub fn invalid(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            ErrorCode::InvalidSpec,
            message,
        )
        .field(field)
    }

    /// 404.
    pub fn not_found(message: impl Into<String>) -> Self {
        Self::new(StatusCode::NOT_FOUND, ErrorCode::NotFound, message)
    }

    /// 503 with Retry-After.
    pub fn unavailable(code: ErrorCode, message: impl Into<String>, retry_after_s: u64) -> Self {
        let mut e = Self::new(StatusCode::SERVICE_UNAVAILABLE, code, message);
        e.retry_after_s = Some(retry_after_s);
        e
    }

    /// 500; the details are logged, not sent.
    pub fn internal() -> Self {
        Self::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            ErrorCode::Internal,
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
            ApiError::new(StatusCode::NOT_FOUND, ErrorCode::UnknownRobot, e.message).field(e.field)
        } else {
            ApiError::invalid(e.field, e.message)
        }
    }
}

impl From<SimError> for ApiError {
    fn from(e: SimError) -> Self {
        let code = match &e {
            SimError::IkFailed { .. } => ErrorCode::IkFailed,
            SimError::StartInCollision { .. } => ErrorCode::StartInCollision,
            SimError::JointLimit { .. } => ErrorCode::StartOutsideLimits,
            SimError::Controller { .. } => ErrorCode::Singular,
            SimError::NonFinite { .. } => ErrorCode::NonFinite,
            SimError::Cancelled { .. } => {
                return ApiError::unavailable(
                    ErrorCode::Timeout,
                    "the computation exceeded the time limit",
                    5,
                );
            }
            #[allow(unreachable_patterns)]
            _ => ErrorCode::RunFailed,
        };
        ApiError::new(StatusCode::UNPROCESSABLE_ENTITY, code, e.to_string()).field(e.field())
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let body = Body {
            error: Inner {
                code: self.code.as_str(),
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
    fn every_code_serialises_as_its_name_and_names_are_unique() {
        let mut seen = std::collections::BTreeSet::new();
        for c in ErrorCode::ALL {
            assert_eq!(serde_json::to_value(c).unwrap(), c.as_str());
            assert!(seen.insert(c.as_str()), "{c} twice");
        }
    }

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
