# The motionstyle CLI in a container, for sharded studio batches (Kubernetes Indexed Job, CI matrix).
# Build from the package root:  docker build -f Packages/deploy/Dockerfile -t motionstyle:0.1.0 .
# The tool is published ReadyToRun for linux-x64, so every short-lived shard process starts on optimised code.
FROM mcr.microsoft.com/dotnet/sdk:10.0 AS build
WORKDIR /src
COPY . .
RUN dotnet publish Packages/MotionStyle.Cli -c Release -r linux-x64 --self-contained false \
      -p:PublishReadyToRun=true -o /app -nologo

FROM mcr.microsoft.com/dotnet/runtime:10.0
# fontconfig: SkiaSharp's native library needs it for 'plot' and 'report'; extraction and batch do not.
RUN apt-get update && apt-get install -y --no-install-recommends libfontconfig1 && rm -rf /var/lib/apt/lists/*
COPY --from=build /app /opt/motionstyle
RUN ln -s /opt/motionstyle/motionstyle /usr/local/bin/motionstyle
# One server GC heap per core would only cost memory here: a shard runs -j cores clips with workstation GC.
ENV DOTNET_gcServer=0
WORKDIR /data
ENTRYPOINT ["motionstyle"]
CMD ["--help"]
