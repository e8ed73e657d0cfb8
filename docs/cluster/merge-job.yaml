# Merges the shards of docs/cluster/sweep-job.yaml once that Job is complete.
apiVersion: batch/v1
kind: Job
metadata:
  name: deft-sweep-merge
spec:
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: deft:latest
          workingDir: /deft
          command: ["/bin/sh", "-c"]
          args:
            - >-
              deft sweep merge /results/shard-*-of-8.csv
              --csv /results/grasp-friction.csv
              --summary /results/grasp-friction.summary.json
          volumeMounts:
            - { name: results, mountPath: /results }
      volumes:
        - name: results
          persistentVolumeClaim: { claimName: deft-results }
