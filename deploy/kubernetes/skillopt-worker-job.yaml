# Parallel skillopt worker pods as a Kubernetes Job. The token comes from a Secret:
#
#   kubectl create secret generic skillopt-token --from-file=token=$HOME/.skillopt-token
#   kubectl apply -f deploy/kubernetes/skillopt-worker-job.yaml
#
# Set SKILLOPT_COORDINATOR below to an address the pods reach (a coordinator
# started with `skillopt optimize --listen 0.0.0.0:7878`, outside the cluster or
# behind a Service). Each pod exits 0 when the coordinator ends the run, so the Job
# completes with the run; `kubectl delete job skillopt-worker` stops it early (the
# coordinator re-queues the trials the pods were running). See docs/distributed.md.
apiVersion: batch/v1
kind: Job
metadata:
  name: skillopt-worker
  labels:
    app.kubernetes.io/name: skillopt-worker
spec:
  parallelism: 8          # worker pods at once
  completions: 8          # a pod that ends 0 (run over) counts as one completion
  backoffLimit: 16        # pods that fail (e.g. coordinator unreachable) are retried
  activeDeadlineSeconds: 86400
  ttlSecondsAfterFinished: 3600
  template:
    metadata:
      labels:
        app.kubernetes.io/name: skillopt-worker
    spec:
      restartPolicy: OnFailure
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 65532
      containers:
        - name: worker
          # Built from deploy/container/Dockerfile and pushed to your registry.
          image: registry.example.org/skillopt-worker:latest
          args:
            - --connect
            - $(SKILLOPT_COORDINATOR)
            - --threads
            - $(SKILLOPT_THREADS)
            - --name
            - $(POD_NAME)
          env:
            - name: SKILLOPT_COORDINATOR
              value: "coordinator.example.org:7878"
            - name: SKILLOPT_TOKEN
              valueFrom:
                secretKeyRef:
                  name: skillopt-token
                  key: token
            # One trial thread per CPU of the pod's limit.
            - name: SKILLOPT_THREADS
              valueFrom:
                resourceFieldRef:
                  resource: limits.cpu
                  divisor: "1"
            - name: POD_NAME
              valueFrom:
                fieldRef:
                  fieldPath: metadata.name
          resources:
            requests:
              cpu: "2"
              memory: 512Mi
            limits:
              cpu: "2"
              memory: 1Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
