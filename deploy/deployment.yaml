# nullpath on Kubernetes: one Deployment of replicas behind a Service,
# scaled on CPU, sharing one PostgreSQL store (robots, scenes, stored plans).
# The bearer token and the database URL come from a Secret (see
# secret.example.yaml).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: nullpath
  labels:
    app.kubernetes.io/name: nullpath
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: nullpath
  template:
    metadata:
      labels:
        app.kubernetes.io/name: nullpath
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
      containers:
        - name: nullpath
          image: nullpath:latest
          imagePullPolicy: IfNotPresent
          args: ["--max-concurrency", "2", "--memory-budget-bytes", "536870912"]
          ports:
            - name: http
              containerPort: 8080
          env:
            - name: NULLPATH_TOKEN
              valueFrom:
                secretKeyRef:
                  name: nullpath
                  key: token
            - name: NULLPATH_DATABASE_URL
              valueFrom:
                secretKeyRef:
                  name: nullpath
                  key: database-url
            - name: RUST_LOG
              value: info
          # The memory limit covers the request budget (512 MiB) plus the
          # server's base and the allocator's slack (README: 471 MB peak
          # with six stalled readers of the largest plan).
          resources:
            requests:
              cpu: "1"
              memory: 256Mi
            limits:
              cpu: "2"
              memory: 1Gi
          # Ready while the store is reachable (/readyz); alive while the
          # process answers (/healthz), so a database outage takes the pods
          # out of the Service without restarting them.
          readinessProbe:
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 5
            timeoutSeconds: 2
          livenessProbe:
            httpGet:
              path: /healthz
              port: http
            initialDelaySeconds: 5
            periodSeconds: 10
            timeoutSeconds: 3
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
