# After every shard of k8s-indexed-job.yaml has completed: one pod merges /data/out/shard-* into /data/out/all
# (copies the results and writes summary.md and summary.json; it fails, naming the shard, if one is missing).
apiVersion: batch/v1
kind: Job
metadata:
  name: motionstyle-merge
spec:
  backoffLimit: 1
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: motionstyle:0.1.0
          command: ["/bin/sh", "-c"]
          args: ["exec motionstyle batch-merge /data/out/shard-* -o /data/out/all"]
          resources:
            requests: { cpu: "1", memory: 1Gi }
          volumeMounts:
            - { name: data, mountPath: /data }
      volumes:
        - name: data
          persistentVolumeClaim: { claimName: motionstyle-data }
