//! Bounded memory per request and in all: the response-byte budget, the
//! writer that stops a response at its cap or on cancellation, the body
//! that gives its bytes back to the budget when it is sent or dropped, and
//! the connection wrapper that closes a connection whose reader stalls.
//!
//! The model: a request's peak memory (its samples and its response, upper
//! bounds from [`crate::sim::SizeBound`]) is reserved from one global
//! budget before it waits for a worker. After the run the reservation
//! shrinks to the body's real length, and that is held until the body has
//! been handed to the socket or the connection is gone. A reader that does
//! not read is disconnected after the write timeout, which drops its body.
//! So the memory of every request in flight, finished or not, is within the
//! budget.

use std::io;
use std::pin::Pin;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::task::{Context, Poll};
use std::time::Duration;

use axum::body::Bytes;
use tokio::io::{AsyncRead, AsyncWrite, ReadBuf};
use tokio::sync::{OwnedSemaphorePermit, Semaphore};

/// Budget granularity [bytes]: reservations are whole KiB.
const UNIT: u64 = 1024;
/// Size of the frames a response body is written in [bytes].
const FRAME: usize = 64 * 1024;

/// The global budget of bytes held by requests in flight.
#[derive(Clone, Debug)]
pub(crate) struct ResponseBudget {
    units: Arc<Semaphore>,
    total_units: u32,
}

/// Bytes of the budget held by one request; returned on drop.
#[derive(Debug)]
pub(crate) struct Reservation {
    permit: OwnedSemaphorePermit,
}

impl ResponseBudget {
    /// A budget of `bytes` (rounded down to whole KiB, at least 1 KiB).
    pub(crate) fn new(bytes: u64) -> Self {
        let total_units = (bytes / UNIT).clamp(1, u64::from(u32::MAX >> 3)) as u32;
        Self {
            units: Arc::new(Semaphore::new(total_units as usize)),
            total_units,
        }
    }

    /// The whole budget [bytes].
    pub(crate) fn total_bytes(&self) -> u64 {
        u64::from(self.total_units) * UNIT
    }

    /// Bytes free now.
    pub(crate) fn available_bytes(&self) -> u64 {
        self.units.available_permits() as u64 * UNIT
    }

    fn units(bytes: u64) -> u32 {
        bytes.div_ceil(UNIT).clamp(1, u64::from(u32::MAX)) as u32
    }

    /// Whether `bytes` can ever be reserved.
    pub(crate) fn fits(&self, bytes: u64) -> bool {
        Self::units(bytes) <= self.total_units
    }

    /// Reserve `bytes`, waiting until `deadline`; `None` when the budget
    /// did not free up in time (or can never hold it).
    pub(crate) async fn reserve(
        &self,
        bytes: u64,
        deadline: tokio::time::Instant,
    ) -> Option<Reservation> {
        if !self.fits(bytes) {
            return None;
        }
        let wait = self.units.clone().acquire_many_owned(Self::units(bytes));
        match tokio::time::timeout_at(deadline, wait).await {
            Ok(Ok(permit)) => Some(Reservation { permit }),
            _ => None,
        }
    }
}

impl ResponseBudget {
    /// Grow `reservation` to hold `bytes` without waiting (no-op when it
    /// holds that much); false when the budget has not the difference free
    /// now.
    pub(crate) fn try_grow(&self, reservation: &mut Reservation, bytes: u64) -> bool {
        let need = Self::units(bytes);
        let held = reservation.permit.num_permits() as u32;
        if need <= held {
            return true;
        }
        match self.units.clone().try_acquire_many_owned(need - held) {
            Ok(extra) => {
                reservation.permit.merge(extra);
                true
            }
            Err(_) => false,
        }
    }
}

impl Reservation {
    /// Keep only `bytes` of the reservation (no-op when it holds less).
    pub(crate) fn shrink_to(&mut self, bytes: u64) {
        let keep = ResponseBudget::units(bytes) as usize;
        let held = self.permit.num_permits();
        if held > keep {
            if let Some(extra) = self.permit.split(held - keep) {
                drop(extra);
            }
        }
    }

    /// Bytes held.
    #[cfg(test)]
    pub(crate) fn bytes(&self) -> u64 {
        self.permit.num_permits() as u64 * UNIT
    }
}

/// Why a [`CappedWriter`] refused a write.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum WriteStop {
    /// Over its byte cap.
    Cap,
    /// The request was cancelled (time limit or client gone).
    Cancelled,
}

/// A byte buffer with a cap that also stops when the request's cancel flag
/// is set, so that serialising a big answer honours the time limit.
pub(crate) struct CappedWriter<'a> {
    buf: Vec<u8>,
    cap: usize,
    cancel: &'a AtomicBool,
    stop: Option<WriteStop>,
}

impl<'a> CappedWriter<'a> {
    /// An empty writer of at most `cap` bytes; `reserve` bytes allocated up front.
    pub(crate) fn new(cap: usize, reserve: usize, cancel: &'a AtomicBool) -> Self {
        Self {
            buf: Vec::with_capacity(reserve.min(cap)),
            cap,
            cancel,
            stop: None,
        }
    }

    /// Why writing stopped, if it did.
    pub(crate) fn stopped(&self) -> Option<WriteStop> {
        self.stop
    }

    /// The bytes written.
    pub(crate) fn into_inner(mut self) -> Vec<u8> {
        self.buf.shrink_to_fit();
        self.buf
    }
}

impl io::Write for CappedWriter<'_> {
    fn write(&mut self, data: &[u8]) -> io::Result<usize> {
        if self.cancel.load(Ordering::Relaxed) {
            self.stop = Some(WriteStop::Cancelled);
            return Err(io::Error::other("cancelled"));
        }
        if self.buf.len() + data.len() > self.cap {
            self.stop = Some(WriteStop::Cap);
            return Err(io::Error::new(io::ErrorKind::OutOfMemory, "over the cap"));
        }
        self.buf.extend_from_slice(data);
        Ok(data.len())
    }

    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

/// Bodies and computations at least this large give their freed pages back
/// to the OS [bytes].
pub(crate) const RELEASE_BYTES: u64 = 8 << 20;

/// Give the allocator's free pages back to the OS (glibc's `malloc_trim`):
/// after a large answer is freed, glibc keeps its pages, so a burst of
/// large answers would leave the process at its peak resident size. Called
/// only after bodies or computations of [`RELEASE_BYTES`] or more (it walks
/// the heap: about a millisecond for hundreds of MB).
pub(crate) fn release_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: malloc_trim only returns free memory to the OS; it has no
    // preconditions and touches no live allocation.
    unsafe {
        libc::malloc_trim(0);
    }
}

/// A response body written in frames of 64 KiB that holds its budget
/// reservation until it is finished or dropped (connection closed).
pub(crate) struct BudgetedBody {
    rest: Bytes,
    _reservation: Option<Reservation>,
    /// Its length was at least [`RELEASE_BYTES`]: release memory on drop.
    large: bool,
}

impl Drop for BudgetedBody {
    fn drop(&mut self) {
        if self.large {
            // The bytes first, then their pages.
            self.rest = Bytes::new();
            release_memory();
        }
    }
}

impl BudgetedBody {
    /// The body `bytes`, holding `reservation`.
    pub(crate) fn new(bytes: Vec<u8>, reservation: Option<Reservation>) -> Self {
        Self {
            large: bytes.len() as u64 >= RELEASE_BYTES,
            rest: Bytes::from(bytes),
            _reservation: reservation,
        }
    }
}

impl http_body::Body for BudgetedBody {
    type Data = Bytes;
    type Error = std::convert::Infallible;

    fn poll_frame(
        mut self: Pin<&mut Self>,
        _cx: &mut Context<'_>,
    ) -> Poll<Option<Result<http_body::Frame<Bytes>, Self::Error>>> {
        if self.rest.is_empty() {
            // Done: give the budget back now, not when hyper drops us.
            self._reservation = None;
            return Poll::Ready(None);
        }
        let n = self.rest.len().min(FRAME);
        let chunk = self.rest.split_to(n);
        Poll::Ready(Some(Ok(http_body::Frame::data(chunk))))
    }

    fn is_end_stream(&self) -> bool {
        self.rest.is_empty()
    }

    fn size_hint(&self) -> http_body::SizeHint {
        http_body::SizeHint::with_exact(self.rest.len() as u64)
    }
}

/// A connection whose writes fail with `TimedOut` when the peer has not
/// taken any bytes for `timeout` (a client that stopped reading): hyper then
/// closes the connection and drops the response it was writing.
pub(crate) struct WriteTimeoutIo<S> {
    inner: S,
    timeout: Duration,
    stalled: Option<Pin<Box<tokio::time::Sleep>>>,
}

impl<S> WriteTimeoutIo<S> {
    /// Wrap `inner`.
    pub(crate) fn new(inner: S, timeout: Duration) -> Self {
        Self {
            inner,
            timeout,
            stalled: None,
        }
    }

    /// After a write that did not progress: start the stall timer (once);
    /// ready with the error when it has run out.
    fn stall(&mut self, cx: &mut Context<'_>) -> Poll<io::Error> {
        let timeout = self.timeout;
        let timer = self
            .stalled
            .get_or_insert_with(|| Box::pin(tokio::time::sleep(timeout)));
        timer.as_mut().poll(cx).map(|()| {
            io::Error::new(
                io::ErrorKind::TimedOut,
                "the client did not read the response within the write timeout",
            )
        })
    }
}

use std::future::Future;

impl<S: AsyncRead + Unpin> AsyncRead for WriteTimeoutIo<S> {
    fn poll_read(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &mut ReadBuf<'_>,
    ) -> Poll<io::Result<()>> {
        Pin::new(&mut self.inner).poll_read(cx, buf)
    }
}

impl<S: AsyncWrite + Unpin> WriteTimeoutIo<S> {
    fn guard<T>(
        &mut self,
        cx: &mut Context<'_>,
        polled: Poll<io::Result<T>>,
    ) -> Poll<io::Result<T>> {
        match polled {
            Poll::Pending => self.stall(cx).map(Err),
            ready => {
                self.stalled = None;
                ready
            }
        }
    }
}

impl<S: AsyncWrite + Unpin> AsyncWrite for WriteTimeoutIo<S> {
    fn poll_write(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &[u8],
    ) -> Poll<io::Result<usize>> {
        let polled = Pin::new(&mut self.inner).poll_write(cx, buf);
        self.guard(cx, polled)
    }

    fn poll_write_vectored(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        bufs: &[io::IoSlice<'_>],
    ) -> Poll<io::Result<usize>> {
        let polled = Pin::new(&mut self.inner).poll_write_vectored(cx, bufs);
        self.guard(cx, polled)
    }

    fn is_write_vectored(&self) -> bool {
        self.inner.is_write_vectored()
    }

    fn poll_flush(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        let polled = Pin::new(&mut self.inner).poll_flush(cx);
        self.guard(cx, polled)
    }

    fn poll_shutdown(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.inner).poll_shutdown(cx)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    #[tokio::test]
    async fn reservations_wait_shrink_and_return() {
        let budget = ResponseBudget::new(10 * 1024);
        let soon = || tokio::time::Instant::now() + Duration::from_millis(50);
        let mut a = budget.reserve(8 * 1024, soon()).await.unwrap();
        assert_eq!(budget.available_bytes(), 2 * 1024);
        // Not enough left: times out.
        assert!(budget.reserve(4 * 1024, soon()).await.is_none());
        a.shrink_to(1000);
        assert_eq!(a.bytes(), 1024);
        let b = budget.reserve(4 * 1024, soon()).await.unwrap();
        drop((a, b));
        assert_eq!(budget.available_bytes(), 10 * 1024);
        // Larger than the whole budget: never.
        assert!(!budget.fits(11 * 1024));
        assert!(budget.reserve(11 * 1024, soon()).await.is_none());
    }

    #[tokio::test]
    async fn a_reservation_grows_only_into_free_bytes() {
        let budget = ResponseBudget::new(10 * 1024);
        let soon = tokio::time::Instant::now() + Duration::from_millis(50);
        let mut a = budget.reserve(4 * 1024, soon).await.unwrap();
        let b = budget.reserve(4 * 1024, soon).await.unwrap();
        // Less than it holds: nothing changes.
        assert!(budget.try_grow(&mut a, 1000));
        assert_eq!(a.bytes(), 4 * 1024);
        // Into the 2 KiB left: granted.
        assert!(budget.try_grow(&mut a, 6 * 1024));
        assert_eq!((a.bytes(), budget.available_bytes()), (6 * 1024, 0));
        // Past it: refused, and the reservation is as it was.
        assert!(!budget.try_grow(&mut a, 7 * 1024));
        assert_eq!(a.bytes(), 6 * 1024);
        drop((a, b));
        assert_eq!(budget.available_bytes(), 10 * 1024);
    }

    #[test]
    fn the_capped_writer_stops_at_its_cap_and_on_cancel() {
        let cancel = AtomicBool::new(false);
        let mut w = CappedWriter::new(10, 4, &cancel);
        w.write_all(b"0123456789").unwrap();
        assert!(w.write_all(b"x").is_err());
        assert_eq!(w.stopped(), Some(WriteStop::Cap));
        let mut w = CappedWriter::new(100, 100, &cancel);
        w.write_all(b"ab").unwrap();
        cancel.store(true, Ordering::Relaxed);
        assert!(w.write_all(b"c").is_err());
        assert_eq!(w.stopped(), Some(WriteStop::Cancelled));
    }

    #[tokio::test]
    async fn a_finished_body_returns_its_reservation() {
        use http_body_util::BodyExt;
        let budget = ResponseBudget::new(1 << 20);
        let deadline = tokio::time::Instant::now() + Duration::from_secs(1);
        let r = budget.reserve(300 * 1024, deadline).await.unwrap();
        let body = BudgetedBody::new(vec![7; 200 * 1024], Some(r));
        assert!(budget.available_bytes() < budget.total_bytes());
        let bytes = body.collect().await.unwrap().to_bytes();
        assert_eq!(bytes.len(), 200 * 1024);
        assert_eq!(budget.available_bytes(), budget.total_bytes());
        // Dropped unsent: returned too.
        let r = budget.reserve(300 * 1024, deadline).await.unwrap();
        drop(BudgetedBody::new(vec![1; 10], Some(r)));
        assert_eq!(budget.available_bytes(), budget.total_bytes());
    }

    #[tokio::test]
    async fn a_stalled_writer_times_out() {
        // A duplex pipe with a 1 KiB buffer that nobody reads.
        let (a, _b) = tokio::io::duplex(1024);
        let mut io = WriteTimeoutIo::new(a, Duration::from_millis(100));
        let started = std::time::Instant::now();
        let data = vec![0u8; 64 * 1024];
        let err = tokio::io::AsyncWriteExt::write_all(&mut io, &data)
            .await
            .unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::TimedOut);
        let waited = started.elapsed();
        assert!(waited >= Duration::from_millis(100), "{waited:?}");
    }
}
