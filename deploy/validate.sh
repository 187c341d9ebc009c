#!/usr/bin/env bash
# Validate the Kubernetes manifests offline against the API schemas
# (kubernetes-validate from PyPI bundles them), for the Kubernetes version
# below. Installs the validator if missing.
set -euo pipefail
cd "$(dirname "$0")"
if ! command -v kubernetes-validate >/dev/null; then
    python3 -m pip install -q kubernetes-validate
fi
kubernetes-validate --strict --kubernetes-version 1.30.0 deployment.yaml service.yaml hpa.yaml secret.example.yaml
echo "deploy: manifests valid"
