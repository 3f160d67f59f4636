# A small image with only skillopt-worker, for the Kubernetes Job
# (deploy/kubernetes/skillopt-worker-job.yaml). Build from the repository root:
#   docker build -f deploy/container/Dockerfile -t registry.example.org/skillopt-worker:latest .
FROM rust:1.89-bookworm AS build
WORKDIR /src
COPY . .
RUN cargo build --release --locked -p skillopt-cli --bin skillopt-worker

FROM debian:bookworm-slim
COPY --from=build /src/target/release/skillopt-worker /usr/local/bin/skillopt-worker
USER 65532:65532
ENTRYPOINT ["/usr/local/bin/skillopt-worker"]
