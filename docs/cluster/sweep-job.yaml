# A deft sweep as a Kubernetes Indexed Job: pod K (JOB_COMPLETION_INDEX, from 0) runs
# shard K+1 of `completions`, writing to a shared volume; the merge Job below runs once
# every shard has finished (kubectl wait) and combines them into exactly what
# `deft sweep` gives on one machine.
#
#   kubectl apply -f docs/cluster/sweep-job.yaml
#   kubectl wait --for=condition=complete job/deft-sweep --timeout=2h
#   kubectl apply -f docs/cluster/merge-job.yaml
#
# The image is one with `deft` on its PATH and this repository at /deft (build it from
# the repository with `cargo install --path tasks`); `deft-results` is a
# ReadWriteMany PersistentVolumeClaim that every pod mounts.
apiVersion: batch/v1
kind: Job
metadata:
  name: deft-sweep
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimitPerIndex: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: deft:latest
          workingDir: /deft
          resources:
            requests: { cpu: "4", memory: 512Mi }
            limits: { cpu: "4", memory: 1Gi }
          env:
            - name: SHARDS
              value: "8"
            - name: DEFT_WORKERS
              value: "4"
          command: ["/bin/sh", "-c"]
          args:
            - >-
              K=$((JOB_COMPLETION_INDEX + 1));
              deft sweep tasks/library/sweeps/grasp_friction.sweep.ron --quiet
              --shard "$K/$SHARDS"
              --csv "/results/shard-$K-of-$SHARDS.csv"
              --summary "/results/shard-$K-of-$SHARDS.summary.json"
          volumeMounts:
            - { name: results, mountPath: /results }
      volumes:
        - name: results
          persistentVolumeClaim: { claimName: deft-results }
