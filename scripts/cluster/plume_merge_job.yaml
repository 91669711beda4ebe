# The merge of plume_indexed_job.yaml's shards, applied once that Job is
# complete (Kubernetes has no dependency between Jobs; see docs/cluster.md).
# Writes /results/merged and /results/junit.xml; the pod fails (exit 4) if an
# expectation of the scenario fails, with the merged folder written.
apiVersion: batch/v1
kind: Job
metadata:
  name: plume-merge
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: plume-swarm:latest
          env:
            - name: RESULTS
              value: /results
          command: ["sh", "-c"]
          args: ['exec plume merge "$RESULTS"/shards/*/ --out "$RESULTS/merged" --junit "$RESULTS/junit.xml"']
          volumeMounts:
            - { name: results, mountPath: /results }
      volumes:
        - name: results
          persistentVolumeClaim: { claimName: plume-results }
