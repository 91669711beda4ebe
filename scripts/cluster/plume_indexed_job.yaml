# A batch as a Kubernetes Indexed Job: pod k of `completions` runs shard
# k/completions (`--shard auto` reads JOB_COMPLETION_INDEX; --shard-count must
# equal completions) into /results/shards/k on a volume every pod mounts.
# The image is one you build with `plume` on PATH and the scenarios under
# /opt/plume-swarm/scenarios. A pod that is retried resumes its folder.
#   kubectl apply -f plume_indexed_job.yaml
#   kubectl wait --for=condition=complete job/plume-shards --timeout=24h
#   kubectl apply -f plume_merge_job.yaml
apiVersion: batch/v1
kind: Job
metadata:
  name: plume-shards
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimit: 8
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: plume-swarm:latest
          env:
            - name: SCENARIO
              value: /opt/plume-swarm/scenarios/paper_table1.json
            - name: RESULTS
              value: /results
          command: ["sh", "-c"]
          args: ['exec plume run "$SCENARIO" --shard auto --shard-count 4 --jobs 1 --out "$RESULTS/shards/$JOB_COMPLETION_INDEX" --quiet']
          resources:
            requests: { cpu: "1" }
          volumeMounts:
            - { name: results, mountPath: /results }
      volumes:
        - name: results
          persistentVolumeClaim: { claimName: plume-results }  # ReadWriteMany
