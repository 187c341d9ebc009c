# nullpath: multi-stage build, a small runtime image, a non-root user.
#
#   docker build -t nullpath .
#   docker run -p 8080:8080 nullpath
#
# Build stage: the Rust toolchain (the release build of rapier + axum takes
# several minutes).
FROM rust:1.95-slim-bookworm AS build
WORKDIR /src
COPY Cargo.toml Cargo.lock ./
COPY src src
COPY assets assets
COPY migrations migrations
COPY web/dist web/dist
COPY benches benches
COPY README.md ./
RUN cargo build --release --locked --bin nullpath \
    && strip target/release/nullpath

# Runtime stage: Debian slim with CA certificates and curl for the healthcheck.
FROM debian:bookworm-slim
RUN apt-get update \
    && apt-get install -y --no-install-recommends ca-certificates curl \
    && rm -rf /var/lib/apt/lists/* \
    && useradd --system --uid 10001 --no-create-home nullpath \
    && mkdir /data && chown 10001 /data
COPY --from=build /src/target/release/nullpath /usr/local/bin/nullpath
USER 10001
# The SQLite store of a single replica; several replicas share PostgreSQL
# instead (NULLPATH_DATABASE_URL=postgres://...).
VOLUME ["/data"]
EXPOSE 8080
# Set NULLPATH_TOKEN: the server binds every interface here, and warns
# without a token.
HEALTHCHECK --interval=10s --timeout=3s --start-period=5s --retries=3 \
    CMD curl -fsS http://127.0.0.1:8080/healthz || exit 1
ENTRYPOINT ["nullpath", "serve", "--addr", "0.0.0.0:8080", "--data-dir", "/data"]
