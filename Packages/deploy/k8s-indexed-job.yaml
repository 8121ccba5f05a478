# A studio batch spread over a cluster: a Kubernetes Indexed Job runs N pods, pod i (JOB_COMPLETION_INDEX, 0-based)
# processes shard i+1 of N (every N-th clip by file name), each into its own folder of a shared volume; the merge Job
# below then writes the summary one unsharded run would write, byte for byte (sets, styled clips, summary.md/json).
#
#   kubectl apply -f Packages/deploy/k8s-indexed-job.yaml        # the shards
#   kubectl wait --for=condition=complete job/motionstyle-shards --timeout=24h
#   kubectl apply -f Packages/deploy/k8s-merge-job.yaml           # the merge
#
# Change N in both places below (completions and the --shard argument) together. Clips go in /data/styles and
# /data/neutrals of the volume (a ReadWriteMany claim named motionstyle-data).
apiVersion: batch/v1
kind: Job
metadata:
  name: motionstyle-shards
spec:
  completionMode: Indexed
  completions: 16          # N shards
  parallelism: 16          # pods at once (at most N)
  backoffLimitPerIndex: 2  # a failed shard is retried alone; the others keep their results
  maxFailedIndexes: 4
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: motionstyle:0.1.0
          command: ["/bin/sh", "-c"]
          # JOB_COMPLETION_INDEX is set by Kubernetes in Indexed mode; --shard is 1-based.
          args:
            - >-
              K=$((JOB_COMPLETION_INDEX + 1));
              exec motionstyle batch --styles /data/styles --neutrals /data/neutrals
              -o /data/out/shard-$K -j 2 --shard $K/16
          resources:
            requests: { cpu: "2", memory: 2Gi }
            limits: { memory: 4Gi }
          volumeMounts:
            - { name: data, mountPath: /data }
      volumes:
        - name: data
          persistentVolumeClaim: { claimName: motionstyle-data }
